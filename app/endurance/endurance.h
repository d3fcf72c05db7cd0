// Endurance runs: the full stack over N laps of randomized scenarios (per-lap seeds drawn by
// the scenario: barrier closings, triangle, lead vehicle; camera appearance per lap; start
// offset), compared lap by lap with the privileged expert driving the same seed.
//
// Per lap: time (and the expert's), events, interventions, emergency brakes, takeover requests
// and takeovers, the longest stand at rest while engaged, mean |speed error|
// against the expert's speed at the same arc length (1 m bins visited by both), max |filtered
// jerk| (comfort.h). Over the run: accel range outside emergencies and filtered-jerk p99.
//
// Contract: deterministic for (track, options); a lap that exceeds the sim's max lap time is a
// failed lap (the validator's Timeout), so a run always ends.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/sim/sim_run.h"
#include "track_sim/run_summary.h"

namespace sp::app {

struct EnduranceOptions {
  int laps = 10;
  rt::SimRunOptions run;  ///< run.seed is the run's seed; the operator is the safety driver
  std::function<void(int done, int total, const sim::LapRecord&)> on_lap;
  std::function<void(const rt::TickRecord&)> observer;  ///< every tick (run log)
};

/// The safety driver of endurance runs: engages at 1 s, answers a takeover request after 1 s
/// (cancel, then drives like the expert), drives like the expert whenever the system does not,
/// and re-engages after 3 s disengaged.
rt::OperatorConfig endurance_operator();

struct LapMetrics {
  sim::LapRecord record;
  double expert_time_s = 0.0;
  double speed_error_mps = 0.0;   ///< mean |v - v_expert| over the lap's arc-length bins
  double max_jerk_mps3 = 0.0;
  int interventions = 0;
  int emergency_brakes = 0;
  int takeover_requests = 0;
  int takeovers = 0;
  double standing_engaged_s = 0.0;  ///< longest time at rest while the system was engaged
  double max_tracking_offset_m = 0.0;  ///< largest |filtered offset from the lane centre| (supervisor's lane tracking)
  std::vector<double> speed_by_s_mps;   ///< 1 m bins (NaN: not visited)
  std::vector<double> expert_by_s_mps;
};

/// The CAN link's health over an --over-can run (the app's receive side).
struct CanLinkFigures {
  std::uint64_t frames = 0;          ///< frames put on the bus
  std::uint64_t counter_errors = 0;
  std::uint64_t checksum_errors = 0;
  std::uint64_t timeouts = 0;        ///< times a watched message went stale after the start
};

struct EnduranceResult {
  sim::RunSummary run;
  std::vector<LapMetrics> laps;
  double accel_min_mps2 = 0.0;  ///< outside emergencies, while the system controls speed
  double accel_max_mps2 = 0.0;
  double jerk_p99_mps3 = 0.0;
  double lap_time_ratio = 0.0;  ///< sum of lap times / sum of the expert's
  double engaged_fraction = 0.0;  ///< share of the run's ticks the system controlled an axis
  double max_standing_engaged_s = 0.0;
  double max_tracking_offset_m = 0.0;
  std::optional<CanLinkFigures> can;  ///< over CAN only
  std::string policy;
  [[nodiscard]] int takeover_requests() const;
};

EnduranceResult run_endurance(const sim::Track& track, const EnduranceOptions& options);
std::string endurance_table(const EnduranceResult& result);
/// summary_json's fields plus interventions, emergency_brakes, takeovers, comfort figures,
/// lap_time_ratio and the per-lap table.
std::string endurance_json(const EnduranceResult& result, const sim::Track& track, std::uint64_t seed);

}  // namespace sp::app
