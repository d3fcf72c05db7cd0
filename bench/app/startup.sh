#!/usr/bin/env bash
# Start-up of the command line: wall time per invocation of the file tools in the speedpilot
# front end, next to the same commands in speedpilot-core (which loads LibTorch and OpenCV), in
# one run so the two see the same machine load. N invocations each (default 20); prints the
# median and the mean per invocation.
# Usage: bench/app/startup.sh [N]      (from the repository root, after a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:-20}
BIN=${BIN:-build/bin}
export SPEEDPILOT_ROOT=$PWD
bench() {  # label, command...
  local label=$1; shift
  local times=()
  for _ in $(seq "$N"); do
    local t0 t1
    t0=$(date +%s%N); "$@" >/dev/null 2>&1; t1=$(date +%s%N)
    times+=($(( (t1 - t0) / 1000 )))
  done
  printf '%s\n' "${times[@]}" | sort -n | awk -v l="$label" -v n="$N" \
    '{a[NR]=$1; s+=$1} END {printf "%-44s median %7.1f ms  mean %7.1f ms  (n=%d)\n", l, a[int((NR+1)/2)]/1000, s/NR/1000, n}'
}
for exe in speedpilot speedpilot-core; do
  bench "$exe --help" "$BIN/$exe" --help
  bench "$exe can dump assets/can/speedpilot.dbc" "$BIN/$exe" can dump assets/can/speedpilot.dbc
  bench "$exe tree check assets/trees/demo.xml" "$BIN/$exe" tree check assets/trees/demo.xml
  bench "$exe track check assets/tracks/test_track.yaml" "$BIN/$exe" track check assets/tracks/test_track.yaml
done
echo "shared libraries: speedpilot $(ldd "$BIN/speedpilot" | wc -l), speedpilot-core $(ldd "$BIN/speedpilot-core" | wc -l)"
