#!/bin/sh
# Builds the benchmarks (Release, fuzzylite beside ours), runs them once and writes the
# docs/benchmarks.md-ready tables and plot:
#   bench/results/bench_engines.json   raw Google Benchmark JSON (5 repetitions, medians)
#   bench/results/tables.md            Markdown tables (also printed)
#   docs/images/scaling.svg            the scaling family, log-log
# Usage: scripts/bench.sh [build folder, default build-bench] [-- extra benchmark arguments]
set -eu
cd "$(dirname "$0")/.."
build=${1:-build-bench}
[ $# -gt 0 ] && shift
[ "${1:-}" = "--" ] && shift
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFUZZY_BUILD_BENCHMARKS=ON \
      -DFUZZY_BUILD_TESTS=OFF -DFUZZY_BUILD_MARINE=OFF >/dev/null
cmake --build "$build" -j2 --target bench_engines
mkdir -p bench/results docs/images
scripts/bench_table.py --binary "$build/bench/bench_engines" \
    --save bench/results/bench_engines.json --plot docs/images/scaling.svg \
    --output bench/results/tables.md -- "$@"
