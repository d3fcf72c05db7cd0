#include "controllers/speed_controller_config.h"

#include <cmath>

namespace sp::ctl {

std::string SpeedControllerConfig::validate() const {
  if (auto g = gains.validate(); !g.empty()) return "gains." + g;
  auto finite = [](double v) { return std::isfinite(v); };
  if (!finite(min_accel_mps2) || !(min_accel_mps2 < 0)) return "min_accel_mps2 must be < 0";
  if (!finite(max_accel_mps2) || !(max_accel_mps2 > 0)) return "max_accel_mps2 must be > 0";
  if (!finite(jerk_limit_mps3) || !(jerk_limit_mps3 > 0)) return "jerk_limit_mps3 must be > 0";
  if (!finite(emergency_min_accel_floor_mps2) ||
      !(emergency_min_accel_floor_mps2 <= min_accel_mps2))
    return "emergency_min_accel_floor_mps2 must be <= min_accel_mps2";
  if (!finite(emergency_jerk_limit_mps3) || !(emergency_jerk_limit_mps3 >= jerk_limit_mps3))
    return "emergency_jerk_limit_mps3 must be >= jerk_limit_mps3";
  if (!finite(standstill_speed_mps) || !(standstill_speed_mps >= 0))
    return "standstill_speed_mps must be >= 0";
  if (!finite(stop_approach_speed_mps) || !(stop_approach_speed_mps >= standstill_speed_mps))
    return "stop_approach_speed_mps must be >= standstill_speed_mps";
  if (!finite(standstill_hold_accel_mps2) || !(standstill_hold_accel_mps2 < 0) ||
      standstill_hold_accel_mps2 < min_accel_mps2)
    return "standstill_hold_accel_mps2 must be in [min_accel_mps2, 0)";
  if (!finite(feedforward_gain) || feedforward_gain < 0 || feedforward_gain > 2)
    return "feedforward_gain must be in [0, 2]";
  if (!finite(feedforward_tau_s) || !(feedforward_tau_s > 0)) return "feedforward_tau_s must be > 0";
  if (!finite(approach_jerk_mps3) || approach_jerk_mps3 < 0 || approach_jerk_mps3 > jerk_limit_mps3)
    return "approach_jerk_mps3 must be in [0, jerk_limit_mps3]";
  return {};
}

}  // namespace sp::ctl
