#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan, and runs each for
# SECONDS (default 60) from its seed corpus. Fails on any crash, sanitizer report, leak,
# timeout (-timeout=10 s per input) or out-of-memory (-rss_limit_mb=2048).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# Environment: FUZZ_BUILD_DIR (default build-fuzz), CXX (default clang++-14 or clang++),
# FUZZ_SOURCE_DIR (the CMake project to configure; default the repository).
# New inputs go to $FUZZ_BUILD_DIR/corpus/<target>, crashes to $FUZZ_BUILD_DIR/artifacts/;
# the seed corpora in tests/fuzz/corpus/ are only read.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
build=${FUZZ_BUILD_DIR:-"$root/build-fuzz"}
source_dir=${FUZZ_SOURCE_DIR:-"$root"}
cxx=${CXX:-$(command -v clang++-14 || command -v clang++ || true)}
if [[ -z "$cxx" || "$("$cxx" --version)" != *clang* ]]; then
  echo "fuzz.sh: needs clang++ (libFuzzer); set CXX" >&2
  exit 2
fi
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=(fuzz_json_loader fuzz_rule_parser fuzz_evaluate fuzz_scenario_loader)
fi

cmake -S "$source_dir" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFUZZY_BUILD_FUZZERS=ON -DFUZZY_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

mkdir -p "$build/artifacts"
summary=()
failed=0
for target in "${targets[@]}"; do
  exe=$(find "$build" -name "$target" -type f -perm -u+x | head -n 1)
  work="$build/corpus/$target"
  seeds="$root/tests/fuzz/corpus/$target"
  mkdir -p "$work"
  extra=()
  [[ -f "$root/tests/fuzz/$target.dict" ]] && extra+=("-dict=$root/tests/fuzz/$target.dict")
  log="$build/$target.log"
  echo "=== $target for ${seconds}s (log: $log)"
  status=0
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target-" "${extra[@]}" "$work" "$seeds" >"$log" 2>&1 ||
    status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  units=$(find "$work" -type f | wc -l)
  edges=$(grep -o 'cov: [0-9]*' "$log" | tail -n 1 | cut -d' ' -f2)
  summary+=("$(printf '%-22s %10s runs %8s exec/s %6s corpus files %6s edges  %s' "$target" \
    "${runs:-?}" "${speed:-?}" "$units" "${edges:-?}" "$([[ $status -eq 0 ]] && echo ok || echo FAILED)")")
  if [[ $status -ne 0 ]]; then
    failed=1
    grep -E 'ERROR|SUMMARY|Test unit written|==[0-9]+==' "$log" | head -n 20 >&2 || true
  fi
done
echo "=== summary"
printf '%s\n' "${summary[@]}"
exit "$failed"
