#!/usr/bin/env bash
# Sets up a Debian machine, builds everything (Release) and runs the whole test suite.
# Usage: scripts/test.sh [BUILD_DIR] [extra cmake arguments...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
shift || true
"$root/scripts/setup-debian.sh"
# The README test command must run the PNG reference tests and the Python module's tests,
# never skip them. The module is built for Debian's python3, where setup-debian.sh installs
# NumPy, pybind11, pytest and Dask, not for whichever python3 comes first on PATH.
python=()
if [[ -x /usr/bin/python3 ]]; then python=(-DPython3_EXECUTABLE=/usr/bin/python3); fi
# Both oracle tests take their seed from the commit: the second fuzzylite long run (20,000
# engines) and the 2,000-file Octave run found no disagreement (docs/reliability.md). The empty
# values clear the seeds an older version of this script pinned in a build folder's cache.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFUZZY_REQUIRE_RSVG=ON \
  -DFUZZY_REQUIRE_PYTHON=ON "${python[@]}" \
  -DFUZZY_DIFFERENTIAL_FIXED_SEED= -DFUZZY_FIS_ORACLE_SEED= "$@"
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" -j"$(nproc)" --output-on-failure --timeout 900
