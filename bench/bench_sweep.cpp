// Throughput of `mvff sweep`: seeded random encounters of one simulated hour each, the
// default sweep settings, on 1 and on all threads. Reports scenarios per second.
//
//   build/bench/bench_sweep --benchmark_filter=BM_Sweep

#include <benchmark/benchmark.h>

#include <algorithm>
#include <thread>

#include "fuzzy/io/json_loader.hpp"
#include "marine/sweep.hpp"

namespace {

void BM_Sweep(benchmark::State& state) {
    marine::SweepOptions options;
    options.scenarios = static_cast<std::size_t>(state.range(0));
    options.threads = static_cast<unsigned>(state.range(1));
    options.encounter.track_keeping_rules = FUZZY_BENCH_RULES_DIR "/track_keeping.json";
    options.encounter.collision_avoidance_rules = FUZZY_BENCH_RULES_DIR "/collision_avoidance.json";
    const marine::RuleEngines engines{fuzzy::load_engine(options.encounter.track_keeping_rules),
                                      fuzzy::load_engine(options.encounter.collision_avoidance_rules)};
    double collision_share = 0.0;
    for (auto _ : state) {
        const marine::SweepResult result = marine::run_sweep(options, engines);
        collision_share = result.aggregate.collision_share;
        benchmark::DoNotOptimize(collision_share);
    }
    state.counters["scenarios_per_s"] = benchmark::Counter(
        static_cast<double>(options.scenarios) * static_cast<double>(state.iterations()),
        benchmark::Counter::kIsRate);
}

// 200 encounters a run on one thread and on every core; the rate scales to 10,000 directly
// (the runs are independent). Real time, since the work happens on worker threads.
BENCHMARK(BM_Sweep)
    ->ArgNames({"scenarios", "threads"})
    ->Args({200, 1})
    ->Args({200, static_cast<long>(std::max(1U, std::thread::hardware_concurrency()))})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
