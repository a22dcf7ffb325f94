#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan, and runs each for
# SECONDS (default 60) from its seed corpus. Fails on any crash, sanitizer report, leak,
# timeout (-timeout=10 s per input) or out-of-memory (-rss_limit_mb=2048).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# Without TARGETs, every tests/fuzz/fuzz_*.cpp is a target, and the whole run (build included)
# is kept within FUZZ_STAGE_SECONDS (default 600, CI's budget for this stage): after the build,
# each target gets SECONDS or its share of the time left (less 10 s a target for start-up and
# the final report), whichever is smaller, and never less than 10 s. With explicit TARGETs
# every one gets SECONDS.
# Environment: FUZZ_BUILD_DIR (default build-fuzz), CXX (default clang++-14 or clang++),
# FUZZ_SOURCE_DIR (the CMake project to configure; default the repository),
# FUZZ_STAGE_SECONDS (see above).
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
share_budget=0
if [[ ${#targets[@]} -eq 0 ]]; then
  share_budget=1
  for source in "$source_dir"/tests/fuzz/fuzz_*.cpp; do
    targets+=("$(basename "$source" .cpp)")
  done
fi

cmake -S "$source_dir" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFUZZY_BUILD_FUZZERS=ON -DFUZZY_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

if [[ $share_budget -eq 1 ]]; then
  stage=${FUZZ_STAGE_SECONDS:-600}
  left=$(( stage - SECONDS - 10 * ${#targets[@]} ))
  share=$(( left / ${#targets[@]} ))
  (( share < seconds )) && seconds=$share
  (( seconds < 10 )) && seconds=10
  echo "fuzz.sh: built in ${SECONDS}s; ${#targets[@]} targets, ${seconds}s each (stage budget ${stage}s)"
fi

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
  # Seeds from outside the repository (tests/fuzz/<target>.seeds: one glob a line).
  dirs=("$work" "$seeds")
  if [[ -f "$root/tests/fuzz/$target.seeds" ]]; then
    outside="$build/seeds/$target"
    rm -rf "$outside"
    mkdir -p "$outside"
    while read -r pattern; do
      [[ -z "$pattern" || "$pattern" == \#* ]] && continue
      for file in $pattern; do
        [[ -f "$file" ]] && cp "$file" "$outside/$(echo "$file" | tr / _)"
      done
    done <"$root/tests/fuzz/$target.seeds"
    dirs+=("$outside")
  fi
  log="$build/$target.log"
  echo "=== $target for ${seconds}s (log: $log)"
  status=0
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$target-" "${extra[@]}" "${dirs[@]}" >"$log" 2>&1 ||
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
