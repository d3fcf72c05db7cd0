// Endurance runs: the full stack over N laps of randomized scenarios (per-lap seeds drawn by
// the scenario: barrier closings, triangle, lead vehicle; camera appearance per lap; start
// offset), compared lap by lap with the privileged expert driving the same lap.
//
// Each lap is an episode: a fresh run (car, link, policies, supervisor, tree) that begins
// standing a little before the line at lap k of the seed (sim::SimConfig::first_lap) and ends
// when the lap ends. So a lap depends only on (track, options, k): a failed lap cannot leave
// the car stuck for the next, and `shard` runs laps I, I+N, ... of the same run in another
// process, whose summaries merge_endurance() joins into exactly the unsharded one.
//
// Per lap: time (and the expert's), events, interventions, emergency brakes, takeover requests
// and takeovers, the longest stand at rest while engaged, mean |speed error| against the
// expert's speed at the same arc length (1 m bins visited by both), max |filtered jerk|
// (comfort.h), the unexplained stops (where the system brought the car to rest and the expert,
// shadowing the lap on the same ground truth, had nothing to stop for: a network's phantom stop),
// and what the run's figures are made of (ticks, engaged ticks, acceleration range,
// the jerk histogram, the CAN link's counts). Over the run (summarize()): accel range outside
// emergencies, filtered-jerk p99, lap-time ratio, engaged share, CAN totals. A suite is the
// same run on several tracks (one result per track, suite_json()); shards of a suite merge
// track by track.
//
// Contract: deterministic for (track, options); a lap that exceeds the sim's max lap time is a
// failed lap (the validator's Timeout), so a run always ends. endurance_json() and
// read_endurance_json() round-trip every figure exactly (not the speed profiles: plots only);
// read_endurance_json() throws data::DatasetError "FILE:LINE: field: reason";
// merge_endurance() throws std::invalid_argument naming the shard that does not fit.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/endurance/comfort.h"
#include "runtime/sim/sim_run.h"
#include "track_sim/run_summary.h"

namespace sp::app {

/// Laps index, index + count, index + 2 count, ... (1-based; 1/1 is the whole run).
struct EnduranceShard {
  int index = 1;
  int count = 1;
  [[nodiscard]] bool whole() const { return count == 1; }
  [[nodiscard]] bool has(int lap) const { return (lap - index) % count == 0 && lap >= index; }
  /// "I/N" with 1 <= I <= N; throws std::invalid_argument otherwise.
  static EnduranceShard parse(const std::string& text);
};

struct EnduranceOptions {
  int laps = 10;
  EnduranceShard shard;
  rt::SimRunOptions run;  ///< run.seed is the run's seed; the operator is the safety driver
  std::function<void(int done, int total, const sim::LapRecord&)> on_lap;
  std::function<void(const rt::TickRecord&)> observer;  ///< every tick (run log)
};

/// The CAN link's health over an --over-can lap (the app's receive side).
struct CanLinkFigures {
  std::uint64_t frames = 0;          ///< frames put on the bus
  std::uint64_t counter_errors = 0;
  std::uint64_t checksum_errors = 0;
  std::uint64_t timeouts = 0;        ///< times a watched message went stale after the start
};

/// How long after the expert last would have stopped the car may still come to rest for the same
/// reason: the stack's own lag from a hazard clearing (a barrier opening) to driving on. The
/// oracle's longest over the held-out suite, 10 laps at seed 4242 (113 stops), is 0.91 s.
inline constexpr double kUnexplainedStopLag_s = 2.0;

/// A stop of the system's the expert would not have made (LapMetrics::unexplained_stops).
struct UnexplainedStop {
  double t_s = 0.0;  ///< when the car came to rest (sim time)
  double s_m = 0.0;  ///< where: the ego's arc length
  /// How long before it the expert last would have stopped (inf: not since the lap began).
  double expert_stop_age_s = std::numeric_limits<double>::infinity();
};

struct LapMetrics {
  sim::LapRecord record;
  double expert_time_s = 0.0;
  double speed_error_mps = 0.0;   ///< mean |v - v_expert| over the lap's arc-length bins (NaN: none)
  double max_jerk_mps3 = 0.0;
  int interventions = 0;
  int emergency_brakes = 0;
  int takeover_requests = 0;
  int takeovers = 0;
  double standing_engaged_s = 0.0;  ///< longest time at rest while the system was engaged
  double max_tracking_offset_m = 0.0;  ///< largest |filtered offset from the lane centre| (supervisor's lane tracking)
  double max_sustained_offset_m = 0.0;  ///< largest |offset averaged over distance| (the same check)
  /// Where the car came to rest (data::StopSegmenter) while the system controlled speed, not in a
  /// supervisor's forced stop, and the expert shadowing the lap (sim::ExpertDriver fed the same
  /// ground truth every step, its commands not executed) had not wanted to stop for more than
  /// kUnexplainedStopLag_s: it wanted 1 m/s or more, and no closed barrier, triangle or lead car
  /// had its stop point within 10 m ahead. The oracle's laps have none.
  std::vector<UnexplainedStop> unexplained_stops;
  // What the run's figures are made of:
  std::uint64_t ticks = 0, engaged_ticks = 0;   ///< control ticks; those the system controlled an axis
  double accel_min_mps2 = 0.0, accel_max_mps2 = 0.0;  ///< outside emergencies (when jerk.count() > 0)
  JerkHistogram jerk;
  std::optional<CanLinkFigures> can;
  std::vector<double> speed_by_s_mps;   ///< 1 m bins (NaN: not visited); plots only
  std::vector<double> expert_by_s_mps;
};

struct EnduranceResult {
  std::string track;
  std::uint64_t seed = 1;
  std::string policy;
  bool over_can = false;
  int laps_total = 0;           ///< the run's laps (a shard holds some of them)
  EnduranceShard shard;
  sim::RunSummary run;          ///< the laps' records (and, in process, the trajectory)
  std::vector<LapMetrics> laps;  ///< in lap order
  // summarize():
  double accel_min_mps2 = 0.0;  ///< outside emergencies, while the system controls speed
  double accel_max_mps2 = 0.0;
  double jerk_p99_mps3 = 0.0;
  double lap_time_ratio = 0.0;  ///< sum of lap times / sum of the expert's
  double engaged_fraction = 0.0;  ///< share of the run's ticks the system controlled an axis
  double max_standing_engaged_s = 0.0;
  double max_tracking_offset_m = 0.0;
  double max_sustained_offset_m = 0.0;
  std::optional<CanLinkFigures> can;  ///< over CAN only
  [[nodiscard]] int takeover_requests() const;
  [[nodiscard]] int unexplained_stops() const;
};

EnduranceResult run_endurance(const sim::Track& track, const EnduranceOptions& options);
/// The run's figures from its laps (run.laps and the totals): the one place they are computed.
void summarize(EnduranceResult& result);
/// Joins shards of one run (same track, seed, policy, link, lap count; disjoint laps that
/// cover the run) into the unsharded result.
EnduranceResult merge_endurance(const std::vector<EnduranceResult>& shards, const std::vector<std::string>& names);
std::string endurance_table(const EnduranceResult& result);
/// summary_json's fields plus interventions, emergency_brakes, takeovers, comfort figures,
/// lap_time_ratio and the per-lap table (lap_metrics: everything a merge needs).
std::string endurance_json(const EnduranceResult& result);
/// The totals of a suite over every lap of every track (what suite_json() and the CLI report).
struct SuiteTotals {
  int tracks = 0, laps = 0, laps_failed = 0;
  int collisions = 0, off_track = 0, barrier_violations = 0, timeouts = 0;
  int emergency_brakes = 0, takeover_requests = 0, takeovers = 0, unexplained_stops = 0;
  double engaged_fraction = 0.0;  ///< engaged ticks / ticks, over all laps
  [[nodiscard]] double failed_per_100() const { return laps > 0 ? 100.0 * laps_failed / laps : 0.0; }
};
SuiteTotals suite_totals(const std::vector<EnduranceResult>& tracks);

/// A suite (several tracks): {"suite": [one endurance_json per track, in run order], and the
/// totals over every lap: tracks, laps, laps_failed, failed_laps_per_100, collisions, off_track,
/// barrier_violations, timeouts, emergency_brakes, takeover_requests, takeovers,
/// unexplained_stops, engaged_fraction}; one track: endurance_json().
std::string suite_json(const std::vector<EnduranceResult>& tracks);
/// The track summaries of an endurance_json() or suite_json() file.
std::vector<EnduranceResult> read_endurance_json(const std::string& path);
/// The same from text in memory (`source` names it in messages; the fuzz target).
std::vector<EnduranceResult> parse_endurance_json(const std::string& text, const std::string& source);
/// `endurance merge`: the summaries of several files grouped by track (in the order they first
/// appear) and each group merged (merge_endurance()); throws what merge_endurance() throws.
std::vector<EnduranceResult> merge_endurance_files(const std::vector<std::vector<EnduranceResult>>& files,
                                                   const std::vector<std::string>& names);

}  // namespace sp::app
