#!/usr/bin/env bash
# Static analysis of the project's own sources (fuzzy/ and marine/: libraries, headers, tools):
# clang-tidy with the committed .clang-tidy over a build folder's compile_commands.json, then
# cppcheck. Fails on any finding. Tests, benchmarks and third-party headers are not analysed.
# Usage: scripts/static-analysis.sh [BUILD_DIR]   (default build-tidy; configured if missing)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build-tidy"}
jobs=${JOBS:-$(nproc)}
clang_tidy=$(command -v clang-tidy-14 || command -v clang-tidy)
cd "$root"

if [[ ! -f "$build/compile_commands.json" ]]; then
  # Configuring is enough: no generated sources, so nothing needs building first.
  CXX=${CXX:-$(command -v clang++-14 || command -v clang++ || echo c++)} cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DFUZZY_BUILD_BENCHMARKS=OFF >/dev/null
fi

mapfile -t sources < <(python3 - "$build/compile_commands.json" "$root" <<'PY'
import json, os, sys
root = sys.argv[2]
for entry in json.load(open(sys.argv[1])):
    path = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
    rel = os.path.relpath(path, root)
    if rel.split(os.sep)[0] in ("fuzzy", "marine"):
        print(path)
PY
)
echo "=== clang-tidy ($(basename "$clang_tidy"), ${#sources[@]} files, $jobs jobs)"
status=0
printf '%s\n' "${sources[@]}" | sort -u |
  xargs -P "$jobs" -n 4 "$clang_tidy" -p "$build" --quiet 2>/dev/null >"$build/clang-tidy.log" ||
  status=1
if [[ $status -ne 0 ]] || grep -q 'warning:\|error:' "$build/clang-tidy.log"; then
  cat "$build/clang-tidy.log"
  echo "clang-tidy: findings above" >&2
  exit 1
fi
echo "clang-tidy: no findings"

echo "=== cppcheck"
# missingIncludeSystem: system and third-party headers are not given to cppcheck, by design.
# danglingTemporaryLifetime in plot_command.cpp: a false positive; the temporary string passed
# as a string_view argument lives until the end of the full expression, i.e. past the call.
cppcheck --enable=warning,performance,portability --error-exitcode=1 --inline-suppr \
  --std=c++20 --language=c++ --quiet -j "$jobs" \
  --suppress=missingIncludeSystem \
  --suppress=danglingTemporaryLifetime:fuzzy/cli/plot_command.cpp \
  -I fuzzy/include -I fuzzy/src -I marine/include \
  fuzzy/src fuzzy/cli marine/src marine/cli
echo "cppcheck: no findings"
