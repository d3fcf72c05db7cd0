#!/usr/bin/env bash
# Side-by-side: the C++ nets (nets_bench) and the identical PyTorch model (speednet_torch.py),
# same shapes, same training steps, same thread count, run alternately ROUNDS times on this
# machine so that load drift hits both sides alike. Each run times batch-1 inference, the
# trainer's frame-phase step (default: vanilla on 32 frames) and the end-to-end phase's step
# (nets/phase_e2e.h: 2 x 4 windows of 8 frames after a 24-frame gradient-free burn-in); the
# last lines are the medians over the rounds, C++ next to Python.
#   bench/nets/compare.sh [BUILD_DIR] [THREADS] [ROUNDS] [-- extra args for both, e.g.
#       --e2e-window 16 --e2e-batch 2 --e2e-accum 4, or --train-arch lstm_lp --batch 8 --window 16]
# Needs python3-torch (apt-get install -y python3-torch). Python gets the same glibc malloc
# settings that nets/allocator.h applies inside the C++ binary (without them every tensor
# buffer is mmap'ed and munmap'ed and Python loses on system time, not on the network).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
threads=${2:-2}
rounds=${3:-3}
shift $(( $# < 3 ? $# : 3 ))
[[ "${1:-}" == "--" ]] && shift
export OMP_WAIT_POLICY=PASSIVE
json=$(mktemp)
trap 'rm -f "${json}"' EXIT
for r in $(seq 1 "${rounds}"); do
  echo "== round ${r}: C++ (LibTorch, ${build}/bin/nets_bench) =="
  "${build}/bin/nets_bench" --threads "${threads}" "$@" | tee /dev/stderr | grep '^{' | sed 's/^/cpp /' >> "${json}"
  echo "== round ${r}: Python (PyTorch $(/usr/bin/python3 -c 'import torch; print(torch.__version__)')) =="
  MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=67108864 \
    /usr/bin/python3 bench/nets/speednet_torch.py --threads "${threads}" "$@" | tee /dev/stderr | grep '^{' \
    | sed 's/^/python /' >> "${json}"
done 2>&1
/usr/bin/python3 - "${json}" "${threads}" "${rounds}" <<'PY'
import json, statistics, sys
rows = {"cpp": [], "python": []}
for line in open(sys.argv[1]):
    side, js = line.split(" ", 1)
    rows[side].append(json.loads(js))
print(f"== medians over {sys.argv[3]} rounds, {sys.argv[2]} threads ==")
print(f"{'':<34}{'C++ LibTorch':>14}{'PyTorch':>12}{'C++/Py':>8}")
for key, name in (("both_p50_ms", "inference both nets p50 [ms]"), ("train_frames_per_s", "frame-phase step [frames/s]"),
                  ("e2e_frames_per_s", "end-to-end step [frames/s]")):
    c = statistics.median(r[key] for r in rows["cpp"]) if rows["cpp"] else float("nan")
    p = statistics.median(r[key] for r in rows["python"]) if rows["python"] else float("nan")
    print(f"{name:<34}{c:>14.1f}{p:>12.1f}{(c / p if p else float('nan')):>8.2f}")
PY
