// Runs the privileged expert around a track for a number of laps: the loop behind
// `speedpilot sim --driver expert`, the expert benchmark and the lap tests.
#pragma once

#include <functional>
#include <string>

#include "track_sim/expert_driver.h"
#include "track_sim/run_summary.h"
#include "track_sim/sim_session.h"

namespace sp::sim {

struct ExpertRunOptions {
  int laps = 1;
  SimConfig sim;
  std::string style = "normal";
  /// Called after each completed or failed lap (progress output).
  std::function<void(const LapRecord&)> on_lap;
};

RunSummary run_expert_laps(const Track& track, const ExpertRunOptions& options);

}  // namespace sp::sim
