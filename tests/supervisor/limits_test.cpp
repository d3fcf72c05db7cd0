#include "supervisor/limits.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::sup {
namespace {

TEST(SupLimits, DefaultsValidate) {
  EXPECT_EQ(SupervisorLimits{}.validate(), "");
  EXPECT_LE(SpeedLimits{}.global_cap_mps, kph_to_mps(40.0)) << "track cap is <= 40 kph";
  EXPECT_DOUBLE_EQ(AccelLimits{}.accel_min_mps2, -3.5) << "ISO 15622 envelope";
  EXPECT_DOUBLE_EQ(AccelLimits{}.accel_max_mps2, 2.0) << "ISO 15622 envelope";
}

// Each row breaks one field; the message must name that field (with its struct prefix).
TEST(SupLimits, EachBrokenFieldIsNamed) {
  struct Case {
    void (*mutate)(SupervisorLimits&);
    const char* expected_prefix;
  };
  const Case cases[] = {
      {[](SupervisorLimits& l) { l.speed.global_cap_mps = kph_to_mps(60.0); }, "speed.global_cap_mps"},
      {[](SupervisorLimits& l) { l.speed.a_lat_max_mps2 = 0.0; }, "speed.a_lat_max_mps2"},
      {[](SupervisorLimits& l) { l.speed.min_curvature_1pm = -1.0; }, "speed.min_curvature_1pm"},
      {[](SupervisorLimits& l) { l.speed.max_curvature_1pm = 1e-5; }, "speed.max_curvature_1pm"},
      {[](SupervisorLimits& l) { l.speed.a_lat_command_mps2 = 1.0; }, "speed.a_lat_command_mps2"},
      {[](SupervisorLimits& l) { l.speed.cap_tolerance_mps = -0.1; }, "speed.cap_tolerance_mps"},
      {[](SupervisorLimits& l) { l.accel.accel_max_mps2 = 0.0; }, "accel.accel_max_mps2"},
      {[](SupervisorLimits& l) { l.accel.accel_min_mps2 = 0.5; }, "accel.accel_min_mps2"},
      {[](SupervisorLimits& l) { l.accel.emergency_decel_mps2 = -3.0; }, "accel.emergency_decel_mps2"},
      {[](SupervisorLimits& l) { l.stop.t_react_s = -0.1; }, "stop.t_react_s"},
      {[](SupervisorLimits& l) { l.stop.a_brake_mps2 = 0.0; }, "stop.a_brake_mps2"},
      {[](SupervisorLimits& l) { l.stop.margin_m = std::nan(""); }, "stop.margin_m"},
      {[](SupervisorLimits& l) { l.stop.restart_clearance_m = -1.0; }, "stop.restart_clearance_m"},
      {[](SupervisorLimits& l) { l.mrm.soft_decel_mps2 = 0.0; }, "mrm.soft_decel_mps2"},
      {[](SupervisorLimits& l) { l.mrm.soft_jerk_mps3 = 0.0; }, "mrm.soft_jerk_mps3"},
      {[](SupervisorLimits& l) { l.mrm.critical_decel_mps2 = 1.0; }, "mrm.critical_decel_mps2"},
      {[](SupervisorLimits& l) { l.mrm.critical_jerk_mps3 = -1.0; }, "mrm.critical_jerk_mps3"},
      {[](SupervisorLimits& l) { l.mrm.standstill_speed_mps = 0.0; }, "mrm.standstill_speed_mps"},
      {[](SupervisorLimits& l) { l.takeover.tick_s = 0.0; }, "takeover.tick_s"},
      {[](SupervisorLimits& l) { l.takeover.takeover_request_ticks = 0; }, "takeover.takeover_request_ticks"},
      {[](SupervisorLimits& l) { l.takeover.steer_override_torque_nm = 0.0; }, "takeover.steer_override_torque_nm"},
      {[](SupervisorLimits& l) { l.takeover.max_dt_s = 0.001; }, "takeover.max_dt_s"},
      {[](SupervisorLimits& l) { l.camera.stale_age_s = 0.0; }, "camera.stale_age_s"},
      {[](SupervisorLimits& l) { l.camera.frozen_repeats = 1; }, "camera.frozen_repeats"},
      {[](SupervisorLimits& l) { l.camera.min_rate_hz = 0.0; }, "camera.min_rate_hz"},
      {[](SupervisorLimits& l) { l.camera.nominal_rate_hz = 10.0; }, "camera.nominal_rate_hz"},
      {[](SupervisorLimits& l) { l.camera.rate_filter_alpha = 1.5; }, "camera.rate_filter_alpha"},
      {[](SupervisorLimits& l) { l.camera.future_tolerance_s = -1.0; }, "camera.future_tolerance_s"},
      {[](SupervisorLimits& l) { l.network.late_s = 0.0; }, "network.late_s"},
      {[](SupervisorLimits& l) { l.network.max_target_speed_mps = 30.0; }, "network.max_target_speed_mps"},
      {[](SupervisorLimits& l) { l.network.max_curvature_1pm = 0.0; }, "network.max_curvature_1pm"},
      {[](SupervisorLimits& l) { l.network.future_tolerance_s = -1.0; }, "network.future_tolerance_s"},
      {[](SupervisorLimits& l) { l.bus.vehicle_msg_timeout_s = 0.0; }, "bus.vehicle_msg_timeout_s"},
      {[](SupervisorLimits& l) { l.bus.heartbeat_timeout_s = 0.0; }, "bus.heartbeat_timeout_s"},
      {[](SupervisorLimits& l) { l.bus.error_budget = -1.0; }, "bus.error_budget"},
      {[](SupervisorLimits& l) { l.bus.error_leak_per_s = -1.0; }, "bus.error_leak_per_s"},
      {[](SupervisorLimits& l) { l.agreement.abs_tolerance_mps = 0.0; }, "agreement.abs_tolerance_mps"},
      {[](SupervisorLimits& l) { l.agreement.rel_tolerance = -0.1; }, "agreement.rel_tolerance"},
      {[](SupervisorLimits& l) { l.agreement.persist_s = -0.1; }, "agreement.persist_s"},
      {[](SupervisorLimits& l) { l.tracking.max_offset_m = 0.0; }, "tracking.max_offset_m"},
      {[](SupervisorLimits& l) { l.tracking.time_constant_s = -1.0; }, "tracking.time_constant_s"},
      {[](SupervisorLimits& l) { l.tracking.edge_margin_m = std::nan(""); }, "tracking.edge_margin_m"},
      {[](SupervisorLimits& l) { l.tracking.sustained_offset_m = 0.0; }, "tracking.sustained_offset_m"},
      {[](SupervisorLimits& l) { l.tracking.sustained_distance_m = std::nan(""); }, "tracking.sustained_distance_m"},
      {[](SupervisorLimits& l) { l.stop.a_brake_mps2 = 7.0; }, "stop.a_brake_mps2: must be <= |accel"},
      {[](SupervisorLimits& l) { l.mrm.soft_decel_mps2 = -4.0; }, "mrm.soft_decel_mps2: must be >= accel"},
      {[](SupervisorLimits& l) { l.mrm.critical_decel_mps2 = -7.0; }, "mrm.critical_decel_mps2: must be >= accel"},
  };
  for (const Case& c : cases) {
    SupervisorLimits limits;
    c.mutate(limits);
    const std::string problem = limits.validate();
    EXPECT_EQ(problem.rfind(c.expected_prefix, 0), 0u)
        << "expected '" << c.expected_prefix << "...', got '" << problem << "'";
  }
}

}  // namespace
}  // namespace sp::sup
