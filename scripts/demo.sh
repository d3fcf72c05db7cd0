#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, and runs speedpilot in the
# simulator on the default track. With a display it opens the live window; without one it
# runs headless and writes its outputs under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)" --target speedpilot
mkdir -p out
exec "$BUILD_DIR/bin/speedpilot" sim --driver expert --laps 3 --seed 7 --map out/map.png --json out/sim.json "$@"
