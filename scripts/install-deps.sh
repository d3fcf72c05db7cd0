#!/usr/bin/env bash
# Installs every Debian 12 package speedpilot needs to build, test and run.
# Idempotent: packages already present are skipped, so a second run costs ~1 s.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libopencv-dev libeigen3-dev libbox2d-dev
  libtorch-dev libopenblas0-openmp libgloo-dev   # libgloo-dev: the header of c10d's Gloo process group (train --dist)
  libfuzzylite-dev libtinyxml2-dev libyaml-cpp-dev libcli11-dev
  libspdlog-dev nlohmann-json3-dev librapidcheck-dev
  libsocketcan-dev can-utils
  clang libclang-rt-14-dev   # libFuzzer targets (-DSPEEDPILOT_FUZZ=ON), see docs/can.md
  libgtest-dev libgmock-dev
  gcovr
  xvfb xauth
  python3-torch python3-onnx   # the PyTorch / ONNX bridge (scripts/torch_export), its parity test, bench/nets/compare.sh
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "[install-deps] installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "[install-deps] all packages present"
fi

# LibTorch calls whatever libblas.so.3 the alternatives system selects; the
# reference BLAS is ~5x slower than OpenBLAS for our convolutions.
blas=$(find /usr/lib -path '*openblas-openmp*' -name 'libblas.so.3' 2>/dev/null | head -n 1 || true)
if [ -n "$blas" ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  arch_link=$(update-alternatives --list "libblas.so.3-$(dpkg-architecture -qDEB_HOST_MULTIARCH)" 2>/dev/null | head -n1 || true)
  $SUDO update-alternatives --set "libblas.so.3-$(dpkg-architecture -qDEB_HOST_MULTIARCH)" "$blas" >/dev/null 2>&1 || true
fi
