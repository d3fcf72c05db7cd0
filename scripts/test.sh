#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs every test:
#   1. the Release build (-Werror) and the whole ctest suite;
#   2. scripts/safety-gate.sh: the supervisor, controllers, bt and vehicle_io tests in one Debug
#      build under ASan + UBSan, and line coverage of supervisor/ >= 95 % (gcovr);
#   3. scripts/fuzz.sh: every libFuzzer target over its committed corpus plus 3000 executions
#      from a fixed seed (FUZZ_RUNS, FUZZ_SEED): the same inputs on every machine.
# docs/development.md describes the gates. SPEEDPILOT_GATES=0 runs step 1 only (a quick local
# check; CI always runs all three).
# Usage: ./scripts/test.sh            (build dirs: BUILD_DIR=build, SAFETY_BUILD_DIR=build-safety,
#                                      FUZZ_BUILD_DIR=build-fuzz)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
t0=$(date +%s)
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DSPEEDPILOT_WERROR=ON "${LAUNCHER[@]}"
cmake --build "$BUILD_DIR" -j "$JOBS"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
echo "[test] build + suite: $(( $(date +%s) - t0 )) s"
if [ "${SPEEDPILOT_GATES:-1}" != "0" ]; then
  # Each gate has its own build dir (a BUILD_DIR exported for step 1 must not reach them).
  BUILD_DIR=${SAFETY_BUILD_DIR:-build-safety} JOBS=$JOBS bash scripts/safety-gate.sh 95
  echo "[test] safety gate done: $(( $(date +%s) - t0 )) s"
  BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz} FUZZ_RUNS=${FUZZ_RUNS:-3000} JOBS=$JOBS bash scripts/fuzz.sh
  echo "[test] all gates passed: $(( $(date +%s) - t0 )) s in all"
fi
