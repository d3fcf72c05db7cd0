#!/usr/bin/env bash
# The safety code's gate: one Debug build of the supervisor, controllers, behavior-tree and
# vehicle I/O (CAN, camera) libraries and their tests (nets off), instrumented for ASan + UBSan
# and for gcov at once; every test of those areas runs, and then
#   - any sanitizer report fails the run (halt_on_error, leaks included);
#   - line coverage of supervisor/ (the safety promise) under MIN_LINE_PERCENT fails it (gcovr).
# One build instead of two (coverage and sanitizers each cost a full Debug build of the areas).
# Usage: scripts/safety-gate.sh [MIN_LINE_PERCENT=95]
#   BUILD_DIR (default build-safety), JOBS (default nproc). ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
MIN_LINE=${1:-95}
BUILD_DIR=${BUILD_DIR:-build-safety}
JOBS=${JOBS:-$(nproc)}
AREAS=(supervisor controllers bt vehicle_io)
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
start=$(date +%s)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSPEEDPILOT_SANITIZE=ON -DSPEEDPILOT_COVERAGE=ON \
  -DSPEEDPILOT_WERROR=ON -DSPEEDPILOT_BUILD_NETS=OFF "-DSPEEDPILOT_TEST_AREAS=$(IFS=';'; echo "${AREAS[*]}")" \
  "${LAUNCHER[@]}" >/dev/null
TARGETS=()
for area in "${AREAS[@]}"; do TARGETS+=("tests/$area/all"); done
cmake --build "$BUILD_DIR" -j "$JOBS" --target "${TARGETS[@]}"
find "$BUILD_DIR" -name '*.gcda' -delete  # count this run only
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
# Third-party leaks on refusal paths, each with its reason (the fuzz runs' list).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The supervisor property suite at a tenth of its sequences (1 200): the full 12 000 run in the
# Release test run; here the point is the sanitizers and the lines over the same code paths.
export SPEEDPILOT_PROPERTY_SCALE=${SPEEDPILOT_PROPERTY_SCALE:-0.1}
# Only the areas above are configured (SPEEDPILOT_TEST_AREAS), so every registered test is theirs.
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
echo "[safety-gate] ${AREAS[*]}: clean under ASan + UBSan"
gcovr --root . --filter 'supervisor/' --object-directory "$BUILD_DIR" --print-summary \
  --fail-under-line "$MIN_LINE" "$BUILD_DIR"
echo "[safety-gate] supervisor/ line coverage >= ${MIN_LINE}% ($(( $(date +%s) - start )) s in all)"
