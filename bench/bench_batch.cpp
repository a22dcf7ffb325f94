// The SIMD batch (issue 16, docs/benchmarks.md "SIMD batch"): Engine::evaluate_batch() on one
// thread beside the scalar row loop it replaces (one workspace, evaluate() per row), in one
// run, for the two compiled fast paths it vectorizes: the 210-rule Sugeno grid
// (rules/collision_avoidance.json) and the 3-rule piecewise-linear Mamdani base
// (rules/track_keeping.json). 100,000 rows per iteration, drawn uniformly over each input's
// range with a fixed seed. Read items_per_second (CPU time): evaluations per second per core.
// The /rows:64 cases call evaluate_batch() on 64 rows at a time (what a caller stepping a few
// ships does), where anything the call prepares per call shows.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <random>
#include <span>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

constexpr std::size_t kRows = 100'000;

std::vector<double> uniform_rows(const fuzzy::Engine& engine) {
    std::vector<double> rows;
    std::mt19937_64 rng(20240611);
    for (std::size_t r = 0; r < kRows; ++r) {
        for (const fuzzy::InputVariable& input : engine.inputs()) {
            const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
            rows.push_back(input.range.min + u * (input.range.max - input.range.min));
        }
    }
    return rows;
}

template <bool Simd>
void BM_Batch(benchmark::State& state, const char* file) {
    const auto per_call = static_cast<std::size_t>(state.range(0));  // rows per evaluate_batch() call
    const fuzzy::Engine engine = fuzzy::load_engine(std::filesystem::path(FUZZY_BENCH_RULES_DIR) / file);
    const std::size_t in = engine.inputs().size();
    const std::size_t out = engine.outputs().size();
    const std::vector<double> rows = uniform_rows(engine);
    std::vector<double> outputs(kRows * out);
    fuzzy::Workspace workspace = engine.make_workspace();
    for (auto _ : state) {
        if constexpr (Simd) {
            for (std::size_t r = 0; r < kRows; r += per_call) {
                const std::size_t n = std::min(per_call, kRows - r);
                engine.evaluate_batch(std::span<const double>(rows).subspan(r * in, n * in),
                                      std::span<double>(outputs).subspan(r * out, n * out), 1);
            }
        } else {
            for (std::size_t r = 0; r < kRows; ++r) {
                engine.evaluate(std::span<const double>(rows).subspan(r * in, in),
                                std::span<double>(outputs).subspan(r * out, out), workspace);
            }
        }
        benchmark::DoNotOptimize(outputs.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRows));
}
void BM_BatchSimd(benchmark::State& state, const char* file) { BM_Batch<true>(state, file); }
void BM_BatchScalar(benchmark::State& state, const char* file) { BM_Batch<false>(state, file); }

}  // namespace

BENCHMARK_CAPTURE(BM_BatchSimd, collision210, "collision_avoidance.json")->Arg(kRows)->ArgName("rows")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BatchScalar, collision210, "collision_avoidance.json")->Arg(kRows)->ArgName("rows")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BatchSimd, collision210, "collision_avoidance.json")->Arg(64)->ArgName("rows")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BatchSimd, track_keeping, "track_keeping.json")->Arg(kRows)->ArgName("rows")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BatchScalar, track_keeping, "track_keeping.json")->Arg(kRows)->ArgName("rows")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
