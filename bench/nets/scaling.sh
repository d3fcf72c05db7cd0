#!/usr/bin/env bash
# Data-parallel training throughput on this machine, side by side in one run: the same training
# as 1 rank x 1 thread, 2 ranks x 1 thread (`train --dist`, c10d Gloo over a TCPStore on
# localhost) and 1 rank x 2 threads, ROUNDS times interleaved so that load drift hits each alike.
# Two steps are timed: the frame phase (vanilla SpeedNet, FRAME_BATCH random frames per rank and
# step) and the end-to-end phase (lstm_lp from the shipped SpeedNet, --e2e-from, 2 x 4 windows
# of 8 frames after a 24-frame burn-in per rank and step). Frames/s are the trainer's own
# (OUT.log.csv: every rank's frames together); the all-reduce figure is the trainer's
# "data parallel:" line (mean time of one gradient all-reduce per step, all buckets, waiting for
# the slower rank included); allreduce_bench then times the all-reduce alone, back to back.
#   bench/nets/scaling.sh [BUILD_DIR] [ROUNDS] [STEPS]
# A dataset is recorded once into ${SCALING_DATA:-/tmp/speedpilot_scaling_data} (3 laps, seed 11).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
rounds=${2:-3}
steps=${3:-40}
bin="${build}/bin/speedpilot-core"
export SPEEDPILOT_ROOT=$PWD OMP_WAIT_POLICY=PASSIVE
data=${SCALING_DATA:-/tmp/speedpilot_scaling_data}
[[ -f "${data}/dataset.json" ]] || "${bin}" record --laps 3 --seed 11 --out "${data}" > /dev/null
work=$(mktemp -d)
trap 'rm -rf "${work}"' EXIT
port=$(( 29700 + RANDOM % 200 ))

fps() {  # frames/s of the last epoch in OUT.log.csv (column frames_per_s)
  /usr/bin/python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(r[-1]['frames_per_s'])" "$1.log.csv"
}

train() {  # train NAME RANKS THREADS PHASE
  local name=$1 ranks=$2 threads=$3 phase=$4 out="${work}/$1"
  local args=(train --data "${data}" --threads "${threads}" --val-frames 100 --out "${out}" --overwrite)
  if [[ ${phase} == frames ]]; then
    args+=(--arch vanilla --epochs 1 --max-steps "${steps}" --frame-batch 32)
  else
    args+=(--arch lstm_lp --e2e-from assets/models/speednet --e2e-steps "$(( steps / 4 ))" --e2e-rounds 1)
  fi
  if (( ranks == 1 )); then
    "${bin}" "${args[@]}" > /dev/null 2> "${out}.err"
  else
    port=$(( port + 1 ))
    for r in $(seq 1 $(( ranks - 1 ))); do
      RANK=$r WORLD_SIZE=${ranks} MASTER_ADDR=127.0.0.1 MASTER_PORT=${port} "${bin}" "${args[@]}" --dist > /dev/null 2>&1 &
    done
    RANK=0 WORLD_SIZE=${ranks} MASTER_ADDR=127.0.0.1 MASTER_PORT=${port} "${bin}" "${args[@]}" --dist > /dev/null 2> "${out}.err"
    wait
  fi
  local ar
  ar=$(tr '\r' '\n' < "${out}.err" | grep -o 'mean [0-9.]* ms' | tail -1 | awk '{print $2}' || true)
  echo "${phase} ${name} $(fps "${out}") ${ar:--}"
}

results="${work}/results"
for r in $(seq 1 "${rounds}"); do
  for phase in frames e2e; do
    train 1x1 1 1 "${phase}"
    train 2x1 2 1 "${phase}"
    train 1x2 1 2 "${phase}"
  done | tee -a "${results}" | sed "s/^/round ${r}: /"
done
# The gradient all-reduce alone, back to back (no rank waits for another's compute).
port=$(( port + 1 ))
"${build}/bin/allreduce_bench" --rank 1 --world 2 --port "${port}" &
ar_json=$("${build}/bin/allreduce_bench" --rank 0 --world 2 --port "${port}")
wait
echo "allreduce_bench: ${ar_json}"
/usr/bin/python3 - "${results}" "${rounds}" "${ar_json}" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    phase, name, fps, ar = line.split()
    rows.setdefault((phase, name), []).append((float(fps), None if ar == '-' else float(ar)))
print(f"== medians over {sys.argv[2]} rounds (frames/s: all ranks together) ==")
print(f"{'':<22}{'1 rank x 1 thread':>18}{'2 ranks x 1 thread':>20}{'1 rank x 2 threads':>20}{'all-reduce [ms]':>17}")
for phase, label in (("frames", "frame phase"), ("e2e", "end to end")):
    med = {n: statistics.median(f for f, _ in rows[(phase, n)]) for n in ("1x1", "2x1", "1x2")}
    ar = statistics.median(a for _, a in rows[(phase, "2x1")])
    print(f"{label + ' [frames/s]':<22}{med['1x1']:>18.1f}{med['2x1']:>20.1f}{med['1x2']:>20.1f}{ar:>17.2f}")
import json
a = json.loads(sys.argv[3])
print(f"(the all-reduce column is the trainer's mean per step, waiting for the slower rank included)")
print(f"gradient all-reduce alone, 2 ranks, SpeedNet {a['arch']} ({a['parameters']} parameters, {a['mb']:.2f} MB, "
      f"{a['buckets']} bucket): mean {a['mean_ms']:.2f} ms, p50 {a['p50_ms']:.2f} ms, p90 {a['p90_ms']:.2f} ms")
PY
