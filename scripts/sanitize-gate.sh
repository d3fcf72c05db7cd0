#!/usr/bin/env bash
# ASan + UBSan gate: the supervisor, controllers, behavior-tree and vehicle I/O (CAN, camera)
# tests in a Debug build with -fsanitize=address,undefined (nets off), only those test folders
# built and run. Any sanitizer report fails the run (halt_on_error, leaks included).
# Usage: scripts/sanitize-gate.sh
#   BUILD_DIR (default build-sanitize), JOBS (default nproc). ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-sanitize}
JOBS=${JOBS:-$(nproc)}
AREAS=(supervisor controllers bt vehicle_io)
LAUNCHER=()
command -v ccache >/dev/null && LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
start=$(date +%s)
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSPEEDPILOT_SANITIZE=ON \
  -DSPEEDPILOT_WERROR=ON -DSPEEDPILOT_BUILD_NETS=OFF "-DSPEEDPILOT_TEST_AREAS=$(IFS=';'; echo "${AREAS[*]}")" \
  "${LAUNCHER[@]}" >/dev/null
TARGETS=()
for area in "${AREAS[@]}"; do TARGETS+=("tests/$area/all"); done
cmake --build "$BUILD_DIR" -j "$JOBS" --target "${TARGETS[@]}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The supervisor property suite at a tenth of its sequences (1 200): the full 12 000 run in the
# Release test run; here the point is ASan / UBSan over the same code paths.
export SPEEDPILOT_PROPERTY_SCALE=${SPEEDPILOT_PROPERTY_SCALE:-0.1}
# Only the areas above are configured (SPEEDPILOT_TEST_AREAS), so every registered test is theirs.
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 900
echo "[sanitize-gate] ${AREAS[*]}: clean under ASan + UBSan ($(( $(date +%s) - start )) s)"
