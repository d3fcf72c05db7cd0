// Summary of a run over laps: what `sim`, `endurance` and the benches print and write as JSON.
#pragma once

#include <string>
#include <vector>

#include "track_sim/lap_validator.h"

namespace sp::sim {

struct TrajectorySample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double speed_mps = 0.0;
};

struct RunSummary {
  std::vector<LapRecord> laps;
  std::vector<TrajectorySample> trajectory;  ///< decimated (10 Hz) for maps and plots

  [[nodiscard]] int laps_completed() const;
  [[nodiscard]] int laps_failed() const;
  [[nodiscard]] int count(LapEvent::Kind k) const;
  [[nodiscard]] bool all_valid() const { return laps_failed() == 0 && !laps.empty(); }
};

/// Plain-text per-lap table: lap, time, max speed, stops, events, valid.
std::string format_lap_table(const RunSummary& run);
/// JSON text with laps_completed, laps_failed, collisions, off_track, barrier_violations, ...
std::string summary_json(const RunSummary& run, const std::string& track_name,
                         unsigned long long seed, const std::string& driver);

}  // namespace sp::sim
