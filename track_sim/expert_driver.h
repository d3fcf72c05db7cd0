// The privileged expert driver (the paper's data came from a game AI that knew the scene).
// Path following by pure pursuit on the driven lane, and a speed plan from the lane's curvature
// (lateral-acceleration limit) with comfortable anticipation braking, stops before a closed
// barrier, a triangle or a stopped lead car, following a moving one, restarting when clear.
//
// Contract: drive() is a pure function of the ground truth it is given and of its own state
// (the reaction-delay buffer and the last command); it never reads a clock.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "common/vehicle_state.h"
#include "track_sim/sim_session.h"
#include "track_sim/track.h"

namespace sp::sim {

struct DriverStyle {
  std::string name;
  double accel_mps2 = 1.5;      ///< comfortable acceleration
  double decel_mps2 = 2.0;      ///< comfortable (anticipation) braking
  double lat_accel_mps2 = 2.3;  ///< lateral-acceleration limit in turns
  double reaction_s = 0.4;      ///< delay before hazards are seen
  double cap_fraction = 0.95;   ///< fraction of the speed limit used as cruise speed
  double time_gap_s = 1.6;      ///< following gap to a moving lead vehicle
  double jerk_mps3 = 2.0;       ///< command rate limit for comfort
};

/// The built-in styles: "calm", "normal", "sporty".
const std::vector<DriverStyle>& driver_styles();
/// Throws std::invalid_argument listing the known names.
const DriverStyle& driver_style(const std::string& name);

class ExpertDriver {
 public:
  /// `vehicle` gives the car's length: stop points are measured from its front bumper.
  ExpertDriver(const Track& track, DriverStyle style, const VehicleParams& vehicle = {});

  ActuatorCommand drive(const GroundTruth& truth, double dt_s);

  /// The speed the expert wanted on its last drive() call (a natural "target speed" label).
  [[nodiscard]] double target_speed_mps() const { return target_mps_; }
  /// The planned speed at s from curvature and limits only (no hazards).
  [[nodiscard]] double profile_speed_mps(double s_m) const;
  /// What stops the expert now, if anything ("barrier", "triangle", "lead_vehicle" or "").
  [[nodiscard]] const std::string& stop_cause() const { return stop_cause_; }
  /// Distance from the front bumper to the stop point of the binding hazard (inf if none).
  [[nodiscard]] double stop_distance_m() const { return stop_distance_m_; }
  [[nodiscard]] const DriverStyle& style() const { return style_; }

 private:
  double hazard_speed_limit(const GroundTruth& truth, const std::vector<Hazard>& seen);

  const Track& track_;
  DriverStyle style_;
  double half_length_m_;  ///< centre to front bumper
  std::vector<double> profile_;  ///< on the centreline grid
  std::deque<std::pair<double, std::vector<Hazard>>> seen_;  ///< (t, hazards) for the delay
  double last_accel_mps2_ = 0.0;
  double target_mps_ = 0.0;
  double stop_distance_m_ = 0.0;
  std::string stop_cause_;
};

/// The speed the expert would reach `horizon_s` after `truth` if it drove from there on: a copy
/// of `expert` (its reaction-delay buffer and last command as they are) commands a point-mass car
/// with the vehicle's powertrain (lag from `achieved_accel_mps2`, limits, drag and rolling
/// resistance: LongitudinalModel) along its heading, the hazards where they are, lead vehicles
/// moving on at their speed, for round(horizon_s / dt_s) steps. The on-policy (DAgger) speed
/// label: on the expert's own states it is the speed the expert's recording measures
/// horizon_s later (tests/track_sim/expert_driver_test.cpp says how close).
[[nodiscard]] double expert_speed_after(const ExpertDriver& expert, const GroundTruth& truth,
                                        double achieved_accel_mps2, double horizon_s, double dt_s,
                                        const VehicleParams& vehicle = {});

}  // namespace sp::sim
