// Our engine against fuzzylite on the same rule bases (see docs/benchmarks.md).
//
// fuzzylite's engine is built from `fuzzy::to_fll(ours)`, so both sides evaluate the very same
// definition. Before any timing, the outputs of both sides are compared on every benchmark
// input; the program stops if they differ by more than the bound stated for the rule base.
//
// Rule files are read from FUZZY_RULES_DIR when that environment variable is set, otherwise
// from the source tree (FUZZY_BENCH_RULES_DIR, set by bench/CMakeLists.txt). Diagnostics go
// to stderr so that --benchmark_format=json leaves stdout as pure JSON.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace {

/// Input rows per rule base; a power of two so the row index wraps with a mask.
constexpr std::size_t kRows = 1024;
constexpr std::uint64_t kSeed = 20240611;

std::filesystem::path rules_dir() {
    if (const char* dir = std::getenv("FUZZY_RULES_DIR"); dir != nullptr && *dir != '\0') {
        return dir;
    }
    return FUZZY_BENCH_RULES_DIR;
}

/// One rule base with its benchmark inputs and, when available, fuzzylite's copy of it.
struct Case {
    std::string name;    // benchmark family, e.g. "BM_CollisionAvoidance210"
    std::string file;    // rule file name inside rules_dir()
    double max_abs_diff_bound = 0.0;  // largest accepted |ours - fuzzylite| over all outputs
    fuzzy::Engine ours;
    std::size_t input_count = 0;
    std::size_t output_count = 0;
    std::vector<double> rows{};  // kRows x input_count, row-major
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
    std::unique_ptr<fl::Engine> theirs{};
    std::vector<fl::InputVariable*> their_inputs{};  // non-owning, into *theirs
    std::vector<fl::OutputVariable*> their_outputs{};  // non-owning, into *theirs
#endif

    [[nodiscard]] std::span<const double> row(std::size_t index) const noexcept {
        return std::span<const double>(rows).subspan(index * input_count, input_count);
    }
};

/// Uniform in [0, 1) from the top 53 bits; std::mt19937_64's sequence is fixed by the
/// standard, unlike std::uniform_real_distribution's, so the inputs are the same everywhere.
double unit_uniform(std::mt19937_64& generator) {
    return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "bench_engines: %s\n", message.c_str());
    std::exit(EXIT_FAILURE);
}

Case load_case(std::string name, std::string file, double bound) {
    const std::filesystem::path path = rules_dir() / file;
    std::fprintf(stderr, "%s: %s\n", name.c_str(), path.string().c_str());
    Case c{std::move(name), std::move(file), bound, [&] {
               try {
                   return fuzzy::load_engine(path);
               } catch (const std::exception& error) {
                   fail(std::string("cannot load ") + path.string() + ": " + error.what() +
                        " (set FUZZY_RULES_DIR to the folder of the rule files)");
               }
           }()};
    c.input_count = c.ours.inputs().size();
    c.output_count = c.ours.outputs().size();

    std::mt19937_64 generator(kSeed);
    c.rows.reserve(kRows * c.input_count);
    for (std::size_t r = 0; r < kRows; ++r) {
        for (const fuzzy::InputVariable& input : c.ours.inputs()) {
            c.rows.push_back(input.range.min +
                             unit_uniform(generator) * (input.range.max - input.range.min));
        }
    }

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
    const std::string fll = fuzzy::to_fll(c.ours);
    try {
        c.theirs.reset(fl::FllImporter().fromString(fll));
    } catch (const std::exception& error) {
        fail("fuzzylite cannot import the FLL of " + c.file + ": " + error.what() + "\n" + fll);
    }
    std::string status;
    if (!c.theirs->isReady(&status)) {
        fail("fuzzylite engine of " + c.file + " is not ready:\n" + status);
    }
    if (c.theirs->numberOfInputVariables() != c.input_count ||
        c.theirs->numberOfOutputVariables() != c.output_count) {
        fail("fuzzylite engine of " + c.file + " has a different number of variables");
    }
    for (std::size_t i = 0; i < c.input_count; ++i) {
        c.their_inputs.push_back(c.theirs->getInputVariable(i));
    }
    for (std::size_t j = 0; j < c.output_count; ++j) {
        c.their_outputs.push_back(c.theirs->getOutputVariable(j));
        // Both sides must sample integrating defuzzifiers at the same resolution.
        const int ours_resolution = c.ours.outputs()[j].defuzzifier->resolution();
        if (const auto* integral =
                dynamic_cast<const fl::IntegralDefuzzifier*>(c.their_outputs[j]->getDefuzzifier());
            integral != nullptr && integral->getResolution() != ours_resolution) {
            fail("output " + c.ours.outputs()[j].name + " of " + c.file + ": resolution " +
                 std::to_string(ours_resolution) + " here, " +
                 std::to_string(integral->getResolution()) + " in fuzzylite");
        }
    }
#endif
    return c;
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
/// Evaluates every row on both sides; returns max |ours - fuzzylite| over rows and outputs,
/// counting two NaNs as equal and one NaN as an infinite difference.
double max_abs_difference(Case& c) {
    fuzzy::Workspace workspace = c.ours.make_workspace();
    std::vector<double> ours(c.output_count);
    double worst = 0.0;
    for (std::size_t r = 0; r < kRows; ++r) {
        const std::span<const double> in = c.row(r);
        c.ours.evaluate(in, ours, workspace);
        for (std::size_t i = 0; i < c.input_count; ++i) {
            c.their_inputs[i]->setValue(in[i]);
        }
        c.theirs->process();
        for (std::size_t j = 0; j < c.output_count; ++j) {
            const double theirs = c.their_outputs[j]->getValue();
            const bool ours_nan = std::isnan(ours[j]);
            const bool theirs_nan = std::isnan(theirs);
            const double diff = (ours_nan && theirs_nan) ? 0.0
                                : (ours_nan || theirs_nan)
                                    ? std::numeric_limits<double>::infinity()
                                    : std::abs(ours[j] - theirs);
            worst = std::max(worst, diff);
        }
    }
    return worst;
}
#endif

void bench_ours(benchmark::State& state, const Case& c) {
    fuzzy::Workspace workspace = c.ours.make_workspace();
    std::vector<double> outputs(c.output_count);
    std::size_t row = 0;
    for (auto _ : state) {
        c.ours.evaluate(c.row(row), outputs, workspace);
        for (double& value : outputs) {
            benchmark::DoNotOptimize(value);
        }
        row = (row + 1) & (kRows - 1);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// All kRows rows per iteration through Engine::evaluate_batch on state.range(0) threads;
/// items are evaluations, so items_per_second compares directly with the single path.
void bench_batch(benchmark::State& state, const Case& c) {
    const auto threads = static_cast<unsigned>(state.range(0));
    std::vector<double> outputs(kRows * c.output_count);
    for (auto _ : state) {
        c.ours.evaluate_batch(c.rows, outputs, threads);
        benchmark::DoNotOptimize(outputs.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kRows));
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
void bench_fuzzylite(benchmark::State& state, Case& c) {
    std::size_t row = 0;
    for (auto _ : state) {
        const std::span<const double> in = c.row(row);
        for (std::size_t i = 0; i < c.input_count; ++i) {
            c.their_inputs[i]->setValue(in[i]);
        }
        c.theirs->process();
        for (fl::OutputVariable* output : c.their_outputs) {
            double value = output->getValue();
            benchmark::DoNotOptimize(value);
        }
        row = (row + 1) & (kRows - 1);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
#endif

/// Fixed-count loops for instruction counting under callgrind (`--evaluations=N`), where the
/// iteration counts of the timed loops vary; same work per evaluation as the benchmarks.
[[gnu::noinline]] double evaluate_ours_n(const Case& c, std::size_t evaluations) {
    fuzzy::Workspace workspace = c.ours.make_workspace();
    std::vector<double> outputs(c.output_count);
    double sum = 0.0;
    for (std::size_t n = 0; n < evaluations; ++n) {
        c.ours.evaluate(c.row(n & (kRows - 1)), outputs, workspace);
        for (const double value : outputs) {
            sum += value;
        }
    }
    return sum;
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
[[gnu::noinline]] double evaluate_fuzzylite_n(Case& c, std::size_t evaluations) {
    double sum = 0.0;
    for (std::size_t n = 0; n < evaluations; ++n) {
        const std::span<const double> in = c.row(n & (kRows - 1));
        for (std::size_t i = 0; i < c.input_count; ++i) {
            c.their_inputs[i]->setValue(in[i]);
        }
        c.theirs->process();
        for (fl::OutputVariable* output : c.their_outputs) {
            sum += output->getValue();
        }
    }
    return sum;
}
#endif

/// Removes `--evaluations=N` from argv and returns N, or 0 when absent.
std::size_t take_evaluations_flag(int& argc, char** argv) {
    constexpr const char* kFlag = "--evaluations=";
    std::size_t evaluations = 0;
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], kFlag, std::strlen(kFlag)) == 0) {
            evaluations = std::strtoull(argv[i] + std::strlen(kFlag), nullptr, 10);
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    return evaluations;
}

}  // namespace

int main(int argc, char** argv) {
    // --evaluations=N: run N untimed evaluations per side of each benchmark selected by
    // --benchmark_filter (a substring here), then exit; for callgrind, see docs/benchmarks.md.
    const std::size_t evaluations = take_evaluations_flag(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return EXIT_FAILURE;
    }

    // The Sugeno base is a weighted average of constants: the two sides may differ only by
    // rounding. The Mamdani base integrates by the same midpoint rule on both sides, so the
    // bound is again rounding-sized (the sums run in a different order).
    std::vector<std::unique_ptr<Case>> cases;
    cases.push_back(std::make_unique<Case>(
        load_case("BM_CollisionAvoidance210", "collision_avoidance_paper.json", 1e-6)));
    cases.push_back(
        std::make_unique<Case>(load_case("BM_TrackKeeping3", "track_keeping.json", 1e-6)));

    for (const std::unique_ptr<Case>& c : cases) {
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
        const double diff = max_abs_difference(*c);
        std::fprintf(stderr,
                     "%s: %zu rules, %zu inputs x %zu rows, max |ours - fuzzylite| = %.3g "
                     "(bound %.3g)\n",
                     c->name.c_str(), c->ours.rule_count(), c->input_count, kRows, diff,
                     c->max_abs_diff_bound);
        if (!(diff <= c->max_abs_diff_bound)) {
            fail(c->name + ": our outputs differ from fuzzylite's by " + std::to_string(diff) +
                 ", more than the bound; not benchmarking different computations");
        }
#else
        std::fprintf(stderr, "%s: %zu rules (fuzzylite not built in; no comparison)\n",
                     c->name.c_str(), c->ours.rule_count());
#endif
    }

    if (evaluations > 0) {
        const std::string filter = benchmark::GetBenchmarkFilter();
        const auto selected = [&](const std::string& name) {
            return filter.empty() || filter == "." || filter == "all" ||
                   name.find(filter) != std::string::npos;
        };
        for (const std::unique_ptr<Case>& c : cases) {
            if (selected(c->name + "/ours")) {
                std::fprintf(stderr, "%s/ours: %zu evaluations, checksum %.17g\n",
                             c->name.c_str(), evaluations, evaluate_ours_n(*c, evaluations));
            }
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
            if (selected(c->name + "/fuzzylite")) {
                std::fprintf(stderr, "%s/fuzzylite: %zu evaluations, checksum %.17g\n",
                             c->name.c_str(), evaluations, evaluate_fuzzylite_n(*c, evaluations));
            }
#endif
        }
        return EXIT_SUCCESS;
    }

    for (const std::unique_ptr<Case>& c : cases) {
        Case* raw = c.get();
        benchmark::RegisterBenchmark((c->name + "/ours").c_str(),
                                     [raw](benchmark::State& state) { bench_ours(state, *raw); });
        benchmark::RegisterBenchmark((c->name + "/ours_batch").c_str(),
                                     [raw](benchmark::State& state) { bench_batch(state, *raw); })
            ->ArgName("threads")
            ->Arg(1)
            ->Arg(2)
            ->UseRealTime();
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
        benchmark::RegisterBenchmark(
            (c->name + "/fuzzylite").c_str(),
            [raw](benchmark::State& state) { bench_fuzzylite(state, *raw); });
#endif
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return EXIT_SUCCESS;
}
