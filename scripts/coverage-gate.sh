#!/usr/bin/env bash
# Line-coverage gate of supervisor/ (the safety promise): a separate coverage build of the
# supervisor and its tests only (Debug, --coverage, nets off, TEST_AREAS=supervisor), the
# supervisor tests run, then gcovr over supervisor/ fails below the threshold.
# Usage: scripts/coverage-gate.sh [MIN_LINE_PERCENT=95]
#   BUILD_DIR (default build-coverage), JOBS (default nproc). ccache is used when installed.
# Exit status: non-zero when the build or a test fails, or coverage is under the threshold.
set -euo pipefail
cd "$(dirname "$0")/.."
MIN_LINE=${1:-95}
BUILD_DIR=${BUILD_DIR:-build-coverage}
JOBS=${JOBS:-$(nproc)}
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
start=$(date +%s)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSPEEDPILOT_COVERAGE=ON \
  -DSPEEDPILOT_WERROR=ON -DSPEEDPILOT_BUILD_NETS=OFF -DSPEEDPILOT_TEST_AREAS=supervisor \
  "${LAUNCHER[@]}" >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS" --target tests/supervisor/all
find "$BUILD_DIR" -name '*.gcda' -delete  # count this run only
# All supervisor tests; the property suite at a tenth of its sequences (it adds no lines the
# unit and fault-injection tests miss, and costs minutes at -O0 with --coverage).
SPEEDPILOT_PROPERTY_SCALE=${SPEEDPILOT_PROPERTY_SCALE:-0.1} \
  ctest --test-dir "$BUILD_DIR" -R '^supervisor_' --output-on-failure -j "$JOBS" --timeout 600
gcovr --root . --filter 'supervisor/' --object-directory "$BUILD_DIR" --print-summary \
  --fail-under-line "$MIN_LINE" "$BUILD_DIR"
echo "[coverage-gate] supervisor/ line coverage >= ${MIN_LINE}% ($(( $(date +%s) - start )) s)"
