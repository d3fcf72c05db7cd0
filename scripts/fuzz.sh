#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each one for a bounded time over
# its committed seed corpus (tests/fuzz/corpus/<target>/). Exit status non-zero on any finding.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET=20] [TARGET_REGEX=.]
#   BUILD_DIR (default build-fuzz); artifacts (crashes) land in $BUILD_DIR/fuzz-artifacts/.
# Long runs (the figures of docs/development.md): scripts/fuzz.sh 600
# FUZZ_RUNS=N: instead of a time budget, exactly N executions per target from a fixed seed
# (FUZZ_SEED, default 1): the same inputs on every machine, so a CI gate cannot turn red by
# luck; the README test command uses this (scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-20}
FILTER=${2:-.}
BUILD_DIR=${BUILD_DIR:-build-fuzz}
JOBS=${JOBS:-$(nproc)}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSPEEDPILOT_FUZZ=ON -DSPEEDPILOT_BUILD_NETS=OFF -DBUILD_TESTING=OFF >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzzers
mkdir -p "$BUILD_DIR/fuzz-artifacts"
# Third-party leaks on refusal paths, each with its reason: tests/fuzz/lsan.supp.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0}
failed=0
for bin in "$BUILD_DIR"/bin/fuzz_*; do
  name=$(basename "$bin")
  [[ "$name" =~ $FILTER ]] || continue
  seeds="tests/fuzz/corpus/$name"
  work="$BUILD_DIR/fuzz-work/$name"
  [ -n "${FUZZ_RUNS:-}" ] && rm -rf "$work"  # fixed runs start from the committed corpus only
  mkdir -p "$work"
  [ -d "$seeds" ] && cp -n "$seeds"/* "$work"/ 2>/dev/null || true
  budget_text="${SECONDS_PER_TARGET}s"
  [ -n "${FUZZ_RUNS:-}" ] && budget_text="$FUZZ_RUNS runs (seed ${FUZZ_SEED:-1})"
  echo "[fuzz] $name: $budget_text over $(ls "$work" | wc -l) inputs"
  if [ -n "${FUZZ_RUNS:-}" ]; then budget=(-runs="$FUZZ_RUNS" -seed="${FUZZ_SEED:-1}"); else budget=(-max_total_time="$SECONDS_PER_TARGET"); fi
  if ! "$bin" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$BUILD_DIR/fuzz-artifacts/$name-" "$work" > "$BUILD_DIR/fuzz-$name.log" 2>&1; then
    echo "[fuzz] $name: FINDING (log: $BUILD_DIR/fuzz-$name.log)"; tail -40 "$BUILD_DIR/fuzz-$name.log"; failed=1
  else
    grep -E 'stat::number_of_executed_units|cov:' "$BUILD_DIR/fuzz-$name.log" | tail -2 | sed "s/^/[fuzz] $name: /"
  fi
done
exit $failed
