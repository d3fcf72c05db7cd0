#!/usr/bin/env bash
# The main job of the README: installs what is missing, builds, and runs the live demo in the
# simulator on the default track with the shipped models (assets/models) under the supervisor.
# With a display it opens the window (keys: e engage, b brake, g gas, a/d steer, c cancel,
# o barrier, t triangle, q quit); without one it runs headless with the scripted operator.
# Either way it writes out/demo.avi (the HUD video) and out/demo.png (a screenshot at 20 s).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)" --target speedpilot
mkdir -p out
exec "$BUILD_DIR/bin/speedpilot" demo --laps 1 --duration 120 --video out/demo.avi \
  --screenshot out/demo.png --screenshot-t 20 "$@"
