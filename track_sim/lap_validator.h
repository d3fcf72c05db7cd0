// Lap validation: ordered checkpoints, lap count and time, and the per-lap event record.
//
// Contract: a lap is completed when the ego has passed every checkpoint in order and crosses
// the start/finish line. A lap with a collision, an off-track excursion or a barrier passed
// while not open is failed (valid() is false); other events (stop-distance violations,
// interventions, takeovers) are recorded and counted but do not fail the lap by themselves.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "track_sim/track.h"

namespace sp::sim {

struct LapEvent {
  enum class Kind {
    Collision,
    OffTrack,
    BarrierViolation,
    Timeout,
    StopDistanceViolation,
    Intervention,
    EmergencyBrake,
    Takeover,
  };
  double t_s = 0.0;
  Kind kind = Kind::Collision;
  std::string detail;
};
const char* to_string(LapEvent::Kind k);
/// The kind named `name` (to_string's inverse), or nullopt.
std::optional<LapEvent::Kind> lap_event_kind(const std::string& name);
/// True for the kinds that fail a lap.
bool fails_lap(LapEvent::Kind k);

struct LapRecord {
  int index = 0;          ///< 1-based
  double start_t_s = 0.0;
  double end_t_s = 0.0;
  double max_speed_mps = 0.0;
  int stops = 0;
  bool completed = false;
  std::vector<LapEvent> events;

  [[nodiscard]] double time_s() const { return end_t_s - start_t_s; }
  [[nodiscard]] bool valid() const;
  [[nodiscard]] int count(LapEvent::Kind k) const;
};

/// How long a lap of `lap_length_m` may take before it fails: max(max_lap_time_s, lap_length_m /
/// min_mean_speed_mps) (min_mean_speed_mps <= 0: max_lap_time_s).
double lap_time_limit_s(double lap_length_m, double max_lap_time_s, double min_mean_speed_mps);

class LapValidator {
 public:
  /// A lap longer than `max_lap_time_s` times out (the sim passes lap_time_limit_s()).
  LapValidator(const Track& track, double max_lap_time_s);

  /// Starts counting at lap `first_lap` (1-based); `s_m` is where the ego is now (normally just
  /// before the line).
  void start(double t_s, double s_m, int first_lap = 1);

  struct Sample {
    double t_s = 0.0;
    double s_m = 0.0;         ///< ego centre on the centreline
    double speed_mps = 0.0;
    bool all_corners_on_road = true;
  };
  /// Feeds one physics step; returns the lap record when a lap ends (completed or timed out).
  std::optional<LapRecord> update(const Sample& sample);

  /// Records an event in the current lap (collisions, supervisor events, ...).
  void add_event(double t_s, LapEvent::Kind kind, const std::string& detail);
  /// Called by the session when the ego crosses a barrier's line; `open` is its state then.
  void barrier_crossed(double t_s, std::size_t index, bool open);

  [[nodiscard]] const LapRecord& current() const { return current_; }
  /// The index of the lap before the current one (laps done when the run began at lap 1).
  [[nodiscard]] int laps_done() const { return laps_done_; }
  [[nodiscard]] int next_checkpoint() const { return next_cp_; }
  /// Unwrapped distance driven along the centreline since start().
  [[nodiscard]] double progress_m() const { return progress_m_; }

 private:
  void open_lap(double t_s);

  const Track& track_;
  double max_lap_time_s_;
  std::vector<double> checkpoints_;
  LapRecord current_;
  int laps_done_ = 0;
  int next_cp_ = 0;
  double last_s_m_ = 0.0;
  double progress_m_ = 0.0;
  double lap_origin_m_ = 0.0;  ///< progress at which the current lap's s = 0 lies
  bool off_track_ = false;
  bool moving_ = false;
  bool started_ = false;
};

}  // namespace sp::sim
