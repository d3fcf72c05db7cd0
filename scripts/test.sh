#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs every test:
#   1. the Release build (-Werror) and the whole ctest suite;
# and, with SPEEDPILOT_GATES=1, the gates of the safety code and the loaders (docs/development.md):
#   2. scripts/coverage-gate.sh: line coverage of supervisor/ >= 95 % (gcovr);
#   3. scripts/sanitize-gate.sh: supervisor, controllers, bt and vehicle_io tests under ASan + UBSan;
#   4. scripts/fuzz.sh: every libFuzzer target for a short bounded time over its committed corpus.
# The gates are off by default until each has had one green run on the CI machine (issue 14).
# Usage: ./scripts/test.sh            (build dir: build/, overridable with BUILD_DIR)
#   FUZZ_SECONDS (default 10) per fuzz target.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
t0=$(date +%s)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPEEDPILOT_WERROR=ON
cmake --build "$BUILD_DIR" -j "$JOBS"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
echo "[test] build + suite: $(( $(date +%s) - t0 )) s"
if [ "${SPEEDPILOT_GATES:-0}" = "1" ]; then
  JOBS=$JOBS bash scripts/coverage-gate.sh 95
  JOBS=$JOBS bash scripts/sanitize-gate.sh
  JOBS=$JOBS bash scripts/fuzz.sh "${FUZZ_SECONDS:-10}"
  echo "[test] all gates passed: $(( $(date +%s) - t0 )) s in all"
fi
