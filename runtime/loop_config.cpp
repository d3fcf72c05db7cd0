#include "runtime/loop_config.h"

#include <cmath>

namespace sp::rt {

std::string LoopConfig::validate() const {
  if (tree_file.empty()) return "tree_file is empty";
  if (speed_controller_file.empty()) return "speed_controller_file is empty";
  if (!(std::isfinite(first_policy_dt_s) && first_policy_dt_s > 0.0)) return "first_policy_dt_s must be > 0";
  if (const std::string e = map.validate(); !e.empty()) return "map." + e;
  if (const std::string e = supervisor.validate(); !e.empty()) return "supervisor." + e;
  if (const std::string e = curvature.validate(); !e.empty()) return "curvature." + e;
  if (supervisor.path.recovery_rate_1pmps > curvature.max_rate_1pmps)
    return "supervisor.path.recovery_rate_1pmps must not exceed curvature.max_rate_1pmps (the guard would "
           "model a recovery faster than the car steers)";
  if (supervisor.path.recovery_max_curvature_1pm != curvature.max_curvature_1pm ||
      supervisor.path.recovery_max_lateral_accel_mps2 != curvature.max_lateral_accel_mps2 ||
      supervisor.path.recovery_min_speed_mps != curvature.min_speed_mps)
    return "supervisor.path.recovery_max_* / recovery_min_speed_mps must equal the curvature limiter's bounds "
           "(the guard models the wheel the limiter lets through)";
  if (curvature.max_lateral_accel_mps2 < kCurveCapHeadroom * supervisor.speed.a_lat_max_mps2)
    return "curvature.max_lateral_accel_mps2 must be at least " + std::to_string(kCurveCapHeadroom).substr(0, 4) +
           " x supervisor.speed.a_lat_max_mps2 (at the curve cap's speed the limiter must pass more than the "
           "curve's own curvature, or a car drifting out in the curve cannot be pulled back)";
  if (supervisor.path.recovery_lookahead_min_m != map.follow_lookahead_min_m ||
      supervisor.path.recovery_lookahead_s != map.follow_lookahead_s)
    return "supervisor.path.recovery_lookahead_* must equal map.follow_lookahead_* (the guard models the "
           "fallback the runtime runs)";
  if (supervisor.path.recovery_edge_margin_m < map.corridor_margin_m)
    return "supervisor.path.recovery_edge_margin_m must be >= map.corridor_margin_m (a recovery must stay on the "
           "lane, not in the corridor's margin beyond it)";
  return "";
}

}  // namespace sp::rt
