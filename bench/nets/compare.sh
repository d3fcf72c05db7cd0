#!/usr/bin/env bash
# Side-by-side: the C++ nets (nets_bench) and the identical PyTorch model (speednet_torch.py),
# same shapes, same step, same thread count, run back to back on this machine.
#   bench/nets/compare.sh [BUILD_DIR] [THREADS]     (needs python3-torch: apt-get install -y python3-torch)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
threads=${2:-2}
echo "== C++ (LibTorch, ${build}/bin/nets_bench) =="
"${build}/bin/nets_bench" --threads "${threads}"
echo "== Python (PyTorch $(/usr/bin/python3 -c 'import torch; print(torch.__version__)')) =="
/usr/bin/python3 bench/nets/speednet_torch.py --threads "${threads}"
