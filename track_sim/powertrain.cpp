#include "track_sim/powertrain.h"

#include <algorithm>
#include <cmath>

namespace sp::sim {

double VehicleParams::max_curvature_1pm() const { return std::tan(max_steer_rad) / wheelbase_m; }

std::string VehicleParams::validate() const {
  if (!(mass_kg > 0)) return "mass_kg must be > 0";
  if (!(length_m > 0) || !(width_m > 0)) return "length_m and width_m must be > 0";
  if (!(wheelbase_m > 0) || wheelbase_m > length_m) return "wheelbase_m must be in (0, length_m]";
  if (!(actuator_lag_s >= 0)) return "actuator_lag_s must be >= 0";
  if (!(max_accel_mps2 > 0) || !(max_brake_mps2 > 0)) return "accel/brake limits must be > 0";
  if (!(drag_coeff_1pm >= 0) || !(rolling_resist_mps2 >= 0)) return "resistances must be >= 0";
  if (!(max_steer_rad > 0) || !(steer_rate_rps > 0)) return "steering limits must be > 0";
  if (!(tyre_lateral_grip > 0) || tyre_lateral_grip > 1) return "tyre_lateral_grip must be in (0, 1]";
  return {};
}

double Powertrain::step(double accel_cmd_mps2, double dt_s) {
  if (!(dt_s > 0) || !std::isfinite(accel_cmd_mps2)) return achieved_mps2_;
  const double target = std::clamp(accel_cmd_mps2, -p_.max_brake_mps2, p_.max_accel_mps2);
  // Exact discretisation of a first-order lag, stable for any dt.
  const double alpha = p_.actuator_lag_s > 0 ? 1.0 - std::exp(-dt_s / p_.actuator_lag_s) : 1.0;
  achieved_mps2_ += alpha * (target - achieved_mps2_);
  return achieved_mps2_;
}

double Powertrain::resistance_mps2(double speed_mps) const {
  const double v = std::abs(speed_mps);
  if (v < 1e-3) return 0.0;
  return p_.drag_coeff_1pm * v * v + p_.rolling_resist_mps2;
}

double LongitudinalModel::step(double accel_cmd_mps2, double dt_s) {
  if (!(dt_s > 0)) return speed_mps_;
  const double a_drive = powertrain_.step(accel_cmd_mps2, dt_s);
  double a_net = a_drive - powertrain_.resistance_mps2(speed_mps_);
  const double before = speed_mps_;
  speed_mps_ = std::max(0.0, speed_mps_ + a_net * dt_s);
  // Brakes hold a stopped car; they do not push it backwards.
  accel_mps2_ = (speed_mps_ - before) / dt_s;
  return speed_mps_;
}

}  // namespace sp::sim
