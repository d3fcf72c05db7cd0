#!/usr/bin/env bash
# Side-by-side: the C++ nets (nets_bench) and the identical PyTorch model (speednet_torch.py),
# same shapes, same training step (default: the trainer's frame-phase step, vanilla on 32
# frames), same thread count, run alternately ROUNDS times on this machine so that load drift
# hits both sides alike.
#   bench/nets/compare.sh [BUILD_DIR] [THREADS] [ROUNDS] [-- extra args for both, e.g. --train-arch lstm_lp --batch 8 --window 16]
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
for r in $(seq 1 "${rounds}"); do
  echo "== round ${r}: C++ (LibTorch, ${build}/bin/nets_bench) =="
  "${build}/bin/nets_bench" --threads "${threads}" "$@"
  echo "== round ${r}: Python (PyTorch $(/usr/bin/python3 -c 'import torch; print(torch.__version__)')) =="
  MALLOC_MMAP_THRESHOLD_=33554432 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=67108864 \
    /usr/bin/python3 bench/nets/speednet_torch.py --threads "${threads}" "$@"
done
