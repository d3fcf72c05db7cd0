#include "supervisor/limits.h"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace sp::sup {
namespace {

/// One row per rule: (rule holds, message naming the field). Returns the first failing message.
using Rule = std::pair<bool, const char*>;
std::string first_failure(std::initializer_list<Rule> rules) {
  for (const auto& [ok, message] : rules) {
    if (!ok) return message;
  }
  return {};
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool negative(double x) { return std::isfinite(x) && x < 0.0; }

}  // namespace

std::string SpeedLimits::validate() const {
  return first_failure({
      {positive(global_cap_mps) && global_cap_mps < kAbsoluteSpeedCeiling_mps,
       "global_cap_mps: must be > 0 and < 60 kph"},
      {positive(a_lat_max_mps2), "a_lat_max_mps2: must be > 0"},
      {positive(min_curvature_1pm), "min_curvature_1pm: must be > 0"},
      {positive(max_curvature_1pm) && max_curvature_1pm > min_curvature_1pm,
       "max_curvature_1pm: must be > min_curvature_1pm"},
      {positive(a_lat_command_mps2) && a_lat_command_mps2 >= a_lat_max_mps2,
       "a_lat_command_mps2: must be >= a_lat_max_mps2"},
      {std::isfinite(cap_tolerance_mps) && cap_tolerance_mps >= 0.0,
       "cap_tolerance_mps: must be >= 0"},
      {std::isfinite(cap_release_hold_s) && cap_release_hold_s >= 0.0,
       "cap_release_hold_s: must be >= 0"},
      {positive(curve_preview_decel_mps2), "curve_preview_decel_mps2: must be > 0"},
      {std::isfinite(curve_preview_margin_m) && curve_preview_margin_m >= 0.0,
       "curve_preview_margin_m: must be >= 0"},
      {std::isfinite(curve_preview_response_s) && curve_preview_response_s >= 0.0,
       "curve_preview_response_s: must be >= 0"},
  });
}

std::string AccelLimits::validate() const {
  return first_failure({
      {positive(accel_max_mps2), "accel_max_mps2: must be > 0"},
      {negative(accel_min_mps2), "accel_min_mps2: must be < 0"},
      {negative(emergency_decel_mps2) && emergency_decel_mps2 < accel_min_mps2,
       "emergency_decel_mps2: must be < accel_min_mps2"},
  });
}

std::string StopDistanceParams::validate() const {
  return first_failure({
      {std::isfinite(t_react_s) && t_react_s >= 0.0, "t_react_s: must be >= 0"},
      {positive(a_brake_mps2), "a_brake_mps2: must be > 0"},
      {std::isfinite(margin_m) && margin_m >= 0.0, "margin_m: must be >= 0"},
      {std::isfinite(restart_clearance_m) && restart_clearance_m >= 0.0,
       "restart_clearance_m: must be >= 0"},
      {positive(cap_decel_mps2) && cap_decel_mps2 <= a_brake_mps2, "cap_decel_mps2: must be in (0, a_brake_mps2]"},
      {std::isfinite(cap_react_s) && cap_react_s >= t_react_s, "cap_react_s: must be >= t_react_s"},
      {std::isfinite(approach_band_mps) && approach_band_mps >= 0.0, "approach_band_mps: must be >= 0"},
      {positive(cap_recovery_rate_1ps), "cap_recovery_rate_1ps: must be > 0"},
  });
}

std::string MinimalRiskLimits::validate() const {
  return first_failure({
      {negative(soft_decel_mps2), "soft_decel_mps2: must be < 0"},
      {positive(soft_jerk_mps3), "soft_jerk_mps3: must be > 0"},
      {negative(critical_decel_mps2), "critical_decel_mps2: must be < 0"},
      {positive(critical_jerk_mps3), "critical_jerk_mps3: must be > 0"},
      {positive(standstill_speed_mps), "standstill_speed_mps: must be > 0"},
  });
}

std::string TakeoverLimits::validate() const {
  return first_failure({
      {positive(tick_s), "tick_s: must be > 0"},
      {takeover_request_ticks > 0, "takeover_request_ticks: must be > 0"},
      {positive(steer_override_torque_nm), "steer_override_torque_nm: must be > 0"},
      {positive(max_dt_s) && max_dt_s >= tick_s, "max_dt_s: must be >= tick_s"},
      {positive(soft_disable_jerk_mps3), "soft_disable_jerk_mps3: must be > 0"},
  });
}

std::string CameraWatchdogLimits::validate() const {
  return first_failure({
      {positive(stale_age_s), "stale_age_s: must be > 0"},
      {frozen_repeats >= 2, "frozen_repeats: must be >= 2"},
      {positive(min_rate_hz), "min_rate_hz: must be > 0"},
      {positive(nominal_rate_hz) && nominal_rate_hz > min_rate_hz,
       "nominal_rate_hz: must be > min_rate_hz"},
      {positive(rate_filter_alpha) && rate_filter_alpha <= 1.0,
       "rate_filter_alpha: must be in (0, 1]"},
      {std::isfinite(future_tolerance_s) && future_tolerance_s >= 0.0,
       "future_tolerance_s: must be >= 0"},
  });
}

std::string NetworkWatchdogLimits::validate() const {
  return first_failure({
      {positive(late_s), "late_s: must be > 0"},
      {positive(max_target_speed_mps) && max_target_speed_mps <= kAbsoluteSpeedCeiling_mps,
       "max_target_speed_mps: must be > 0 and <= 60 kph"},
      {positive(max_curvature_1pm), "max_curvature_1pm: must be > 0"},
      {std::isfinite(future_tolerance_s) && future_tolerance_s >= 0.0,
       "future_tolerance_s: must be >= 0"},
  });
}

std::string BusWatchdogLimits::validate() const {
  return first_failure({
      {positive(vehicle_msg_timeout_s), "vehicle_msg_timeout_s: must be > 0"},
      {positive(heartbeat_timeout_s), "heartbeat_timeout_s: must be > 0"},
      {std::isfinite(error_budget) && error_budget >= 0.0, "error_budget: must be >= 0"},
      {std::isfinite(error_leak_per_s) && error_leak_per_s >= 0.0,
       "error_leak_per_s: must be >= 0"},
      {std::isfinite(future_tolerance_s) && future_tolerance_s >= 0.0,
       "future_tolerance_s: must be >= 0"},
  });
}

std::string SpeedAgreementLimits::validate() const {
  return first_failure({
      {positive(abs_tolerance_mps), "abs_tolerance_mps: must be > 0"},
      {std::isfinite(rel_tolerance) && rel_tolerance >= 0.0, "rel_tolerance: must be >= 0"},
      {std::isfinite(persist_s) && persist_s >= 0.0, "persist_s: must be >= 0"},
  });
}

std::string VehicleFootprint::validate() const {
  return first_failure({
      {positive(length_m), "length_m: must be > 0"},
      {positive(width_m), "width_m: must be > 0"},
      {std::isfinite(centre_ahead_of_ref_m) && std::abs(centre_ahead_of_ref_m) <= length_m,
       "centre_ahead_of_ref_m: must be finite and within +-length_m"},
  });
}

std::string PathGuardLimits::validate() const {
  if (!(std::isfinite(lateral_persistence_s) && lateral_persistence_s > 0.0 && lateral_persistence_s <= 5.0))
    return "lateral_persistence_s must be in (0, 5]";
  if (!(std::isfinite(persistence_min_m) && persistence_min_m > 0.0 && persistence_min_m <= max_horizon_m))
    return "persistence_min_m must be in (0, max_horizon_m]";
  if (!(std::isfinite(same_obstacle_tolerance_m) && same_obstacle_tolerance_m >= 0.0))
    return "same_obstacle_tolerance_m must be >= 0";
  if (std::string problem = footprint.validate(); !problem.empty()) return "footprint." + problem;
  return first_failure({
      {std::isfinite(obstacle_clearance_m) && obstacle_clearance_m >= 0.0,
       "obstacle_clearance_m: must be >= 0"},
      {positive(sample_step_m) && sample_step_m <= 1.0, "sample_step_m: must be in (0, 1]"},
      {positive(max_horizon_m) && max_horizon_m <= 200.0, "max_horizon_m: must be in (0, 200]"},
      {std::isfinite(request_margin_m) && request_margin_m >= 0.0, "request_margin_m: must be >= 0"},
      {std::isfinite(recovery_hold_s) && recovery_hold_s >= 0.0 && recovery_hold_s <= lateral_persistence_s,
       "recovery_hold_s: must be in [0, lateral_persistence_s]"},
      {positive(recovery_rate_1pmps) && recovery_rate_1pmps <= 10.0, "recovery_rate_1pmps: must be in (0, 10]"},
      {positive(recovery_max_curvature_1pm), "recovery_max_curvature_1pm: must be > 0"},
      {positive(recovery_max_lateral_accel_mps2), "recovery_max_lateral_accel_mps2: must be > 0"},
      {positive(recovery_min_speed_mps), "recovery_min_speed_mps: must be > 0"},
      {positive(recovery_lookahead_min_m) && recovery_lookahead_min_m <= max_horizon_m,
       "recovery_lookahead_min_m: must be in (0, max_horizon_m]"},
      {std::isfinite(recovery_lookahead_s) && recovery_lookahead_s >= 0.0 && recovery_lookahead_s <= 10.0,
       "recovery_lookahead_s: must be in [0, 10]"},
      {std::isfinite(recovery_edge_margin_m) && recovery_edge_margin_m >= 0.0,
       "recovery_edge_margin_m: must be >= 0"},
      {positive(stale_age_s), "stale_age_s: must be > 0"},
      {std::isfinite(future_tolerance_s) && future_tolerance_s >= 0.0,
       "future_tolerance_s: must be >= 0"},
      {positive(max_point_spacing_m), "max_point_spacing_m: must be > 0"},
      {positive(max_obstacle_radius_m), "max_obstacle_radius_m: must be > 0"},
  });
}

std::string LivenessLimits::validate() const {
  return first_failure({
      {positive(standstill_timeout_s), "standstill_timeout_s: must be > 0"},
  });
}

std::string LaneTrackingLimits::validate() const {
  return first_failure({
      {positive(max_offset_m), "max_offset_m: must be > 0"},
      {positive(time_constant_s), "time_constant_s: must be > 0"},
      {std::isfinite(edge_margin_m) && edge_margin_m >= 0.0, "edge_margin_m: must be >= 0"},
      {positive(sustained_offset_m), "sustained_offset_m: must be > 0"},
      {positive(sustained_distance_m), "sustained_distance_m: must be > 0"},
  });
}

std::string SupervisorLimits::validate() const {
  const std::pair<const char*, std::string> parts[] = {
      {"speed.", speed.validate()},       {"accel.", accel.validate()},
      {"stop.", stop.validate()},         {"mrm.", mrm.validate()},
      {"takeover.", takeover.validate()}, {"camera.", camera.validate()},
      {"network.", network.validate()},   {"bus.", bus.validate()},
      {"agreement.", agreement.validate()}, {"path.", path.validate()},
      {"liveness.", liveness.validate()},  {"tracking.", tracking.validate()},
  };
  for (const auto& [prefix, problem] : parts) {
    if (!problem.empty()) return prefix + problem;
  }
  // Cross-struct rules: the stop distance must assume no more braking than the emergency
  // brake delivers, and the minimal-risk profiles must stay inside the emergency limit.
  return first_failure({
      {stop.a_brake_mps2 <= -accel.emergency_decel_mps2,
       "stop.a_brake_mps2: must be <= |accel.emergency_decel_mps2|"},
      {mrm.soft_decel_mps2 >= accel.accel_min_mps2,
       "mrm.soft_decel_mps2: must be >= accel.accel_min_mps2"},
      {mrm.critical_decel_mps2 >= accel.emergency_decel_mps2,
       "mrm.critical_decel_mps2: must be >= accel.emergency_decel_mps2"},
      // The soft-disable ramp takes positive accel away before the countdown ends, so the soft
      // minimal-risk stop always starts at <= 0 without a step.
      {takeover.takeover_request_ticks * takeover.tick_s >=
           accel.accel_max_mps2 / takeover.soft_disable_jerk_mps3,
       "takeover.takeover_request_ticks: countdown must cover accel_max / soft_disable_jerk"},
  });
}

}  // namespace sp::sup
