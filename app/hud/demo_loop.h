// The demo loop: the one runtime on the simulated car (rt::SimRun, direct or over CAN), the HUD, the operator (keyboard in a window, or a script
// headless), an optional MJPG video (one HUD frame per camera frame) and screenshot.
//
// Window mode paces the loop to real time (the only wall-clock read, for the person watching);
// headless mode runs as fast as it can. Both are deterministic in what the loop does given the
// script. The loop ends after `laps` laps, on 'q', or at max_time_s of simulated time.
//
// Contract: throws std::runtime_error when the video or screenshot cannot be written.
#pragma once

#include <optional>
#include <string>

#include "runtime/sim/operator_script.h"
#include "runtime/sim/sim_run.h"
#include "track_sim/run_summary.h"

namespace sp::hud {

struct DemoOptions {
  rt::SimRunOptions run;  ///< run.seed is the demo's seed
  int laps = 1;
  double max_time_s = 600.0;
  bool headless = true;
  rt::OperatorScript script = rt::OperatorScript::default_demo();
  std::string video;             ///< .avi (MJPG) path; empty: none
  std::string screenshot;        ///< PNG of the window at screenshot_t_s; empty: none
  double screenshot_t_s = 30.0;  ///< (or the last frame, if the run ends earlier)
  std::string log;               ///< run log path; empty: none
};

struct DemoResult {
  sim::RunSummary run;
  std::size_t video_frames = 0;
  bool quit = false;
  double end_t_s = 0.0;
};

DemoResult run_demo(const sim::Track& track, const DemoOptions& options);

}  // namespace sp::hud
