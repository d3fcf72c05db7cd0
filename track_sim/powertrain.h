// Longitudinal actuator and resistance model shared by the Box2D vehicle and by the pure
// point-mass model that the controller tests run against: same lag, limits and drag.
//
// Contract: step() with dt_s <= 0 or a non-finite command leaves the state unchanged
// (the command is held, never interpreted as zero).
#pragma once

#include "track_sim/vehicle_params.h"

namespace sp::sim {

class Powertrain {
 public:
  explicit Powertrain(const VehicleParams& params) : p_(params) {}

  /// Advances the actuator lag and returns the achieved traction/brake acceleration (m/s^2),
  /// before resistances, clamped to the vehicle's limits.
  double step(double accel_cmd_mps2, double dt_s);

  /// Drag plus rolling resistance at this speed (m/s^2, >= 0, opposing motion).
  [[nodiscard]] double resistance_mps2(double speed_mps) const;

  [[nodiscard]] double achieved_accel_mps2() const { return achieved_mps2_; }
  void reset(double achieved_mps2 = 0.0) { achieved_mps2_ = achieved_mps2; }

 private:
  VehicleParams p_;
  double achieved_mps2_ = 0.0;
};

/// Point-mass longitudinal vehicle: Powertrain + resistances, speed never negative.
/// Used by controller tests and benchmarks; the Box2D vehicle uses the same Powertrain.
class LongitudinalModel {
 public:
  /// `achieved_accel_mps2`: the actuator's state to start from (what Powertrain achieved last).
  explicit LongitudinalModel(const VehicleParams& params, double speed_mps = 0.0, double achieved_accel_mps2 = 0.0)
      : powertrain_(params), speed_mps_(speed_mps) {
    powertrain_.reset(achieved_accel_mps2);
  }

  /// Returns the new speed (m/s).
  double step(double accel_cmd_mps2, double dt_s);

  [[nodiscard]] double speed_mps() const { return speed_mps_; }
  /// Net acceleration over the last step (m/s^2), what an IMU would read.
  [[nodiscard]] double accel_mps2() const { return accel_mps2_; }

 private:
  Powertrain powertrain_;
  double speed_mps_;
  double accel_mps2_ = 0.0;
};

}  // namespace sp::sim
