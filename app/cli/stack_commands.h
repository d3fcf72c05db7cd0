// The commands that run the stack or the networks (LibTorch, OpenCV's video and HighGUI, the
// renderer): they live in `speedpilot-core`. The `speedpilot` front end, which starts in a few
// milliseconds (no LibTorch, no OpenCV initializers), runs the file tools itself (track check /
// generate / reverse, can, tree) and hands these to `speedpilot-core` next to it with the same arguments (execv), so a
// script that checks 500 files does not pay LibTorch's start-up 500 times.
#pragma once

#include <array>
#include <string_view>

namespace sp::app {

struct StackCommand {
  std::string_view name;
  std::string_view help;
};

/// Every sub-command of speedpilot-core that the front end does not run itself (the help texts
/// are those the core registers; tests/app/cli checks that the two lists agree).
inline constexpr std::array<StackCommand, 12> kStackCommands{{
    {"sim", "Drive a driver around a track in the simulator (headless)"},
    {"demo", "Live demo: camera + VisualBackProp, minimap, speed chart, supervisor, tree"},
    {"endurance", "Run the full stack over randomized laps; fail on any failed lap"},
    {"replay", "Re-run supervisor and controllers on a run log; report differences"},
    {"drive", "Drive a car over CAN: camera + networks + supervisor + tree"},
    {"car-sim", "Run the simulated car as the other end of a CAN bus"},
    {"record", "Record a dataset: the expert (or, with --policy net, the networks) drives randomized laps under the camera"},
    {"import", "Import a real recording (video + speed log CSV t_s,speed_mps) as a dataset"},
    {"dataset", "Dataset tools"},
    {"train", "Train SpeedNet or LateralNet on recorded datasets"},
    {"eval", "Offline speed / acceleration / curvature errors of models on datasets"},
    {"explain", "VisualBackProp overlays (PNG + MJPG video) of a model on a sequence"},
}};

/// `track map` draws with OpenCV's image codecs: handed over too.
inline constexpr StackCommand kStackTrackMap{"map", "Draw a track's top-down map (PNG)"};

}  // namespace sp::app
