// Physical parameters of the ego vehicle and its actuators. Every default carries its unit;
// validate() is called at load time (STYLE.md item 5), never in the loop.
#pragma once

#include <string>

namespace sp::sim {

struct VehicleParams {
  double mass_kg = 1400.0;
  double length_m = 4.3;
  double width_m = 1.8;
  double wheelbase_m = 2.6;
  double actuator_lag_s = 0.3;        ///< first-order lag, command -> achieved acceleration
  double max_accel_mps2 = 3.0;        ///< powertrain limit at the wheels
  double max_brake_mps2 = 9.0;        ///< brake limit, positive number
  double drag_coeff_1pm = 0.00035;    ///< aerodynamic drag: a_drag = c * v^2  (0.5*rho*Cd*A/m)
  double rolling_resist_mps2 = 0.12;  ///< rolling resistance deceleration while moving
  double max_steer_rad = 0.6;         ///< road-wheel angle limit
  double steer_rate_rps = 0.7;        ///< road-wheel angle rate limit
  double tyre_lateral_grip = 0.95;    ///< fraction of lateral slip velocity removed per step

  /// The tightest curvature the steering reaches (1/m): tan(max_steer_rad) / wheelbase_m
  /// (0.263: a 3.8 m turning radius with the defaults).
  [[nodiscard]] double max_curvature_1pm() const;

  /// Empty string when the parameters are usable, else the first problem found.
  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::sim
