// Supervisor facade: wiring of checks, state machine, events and counters.
#include "supervisor/supervisor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "support/harness.h"

namespace sp::sup {
namespace {

using test::engage;
using test::healthy_input;

bool has_event(const SupervisorDecision& d, EventKind k, std::string_view detail_part = "") {
  return std::any_of(d.events.begin(), d.events.end(), [&](const Event& e) {
    return e.kind == k && e.detail.find(detail_part) != std::string::npos;
  });
}

TEST(SupSupervisor, RejectsInvalidLimitsAtConstruction) {
  SupervisorLimits bad;
  bad.accel.accel_max_mps2 = -1.0;
  EXPECT_THROW(Supervisor{bad}, std::invalid_argument);
}

TEST(SupSupervisor, StartsDisengagedAndEngagesOnRequest) {
  Supervisor sup;
  const SupervisorDecision first = sup.step(healthy_input(0, 5.0));
  EXPECT_EQ(first.state, State::kDisengaged);
  EXPECT_FALSE(first.active);
  EXPECT_EQ(sup.gate(first, {1.0, 0.1}).accel_mps2, 0.0);

  SupervisorInput in = healthy_input(1, 5.0);
  in.op.engage = true;
  const SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kEngaged);
  EXPECT_TRUE(d.engaged && d.longitudinal_active && d.lateral_active);
  EXPECT_TRUE(has_event(d, EventKind::kStateChanged, "disengaged->engaged (engage)"));
  EXPECT_DOUBLE_EQ(d.target_speed_mps, 8.0);
  EXPECT_EQ(d.accel.max_mps2, 2.0);
}

TEST(SupSupervisor, EngageRefusedWhileANoEntryConditionHolds) {
  Supervisor sup;
  SupervisorInput in = healthy_input(0, 5.0);
  in.frame = FrameMeta{};  // no camera frame yet
  in.op.engage = true;
  const SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kDisengaged);
  EXPECT_TRUE(has_event(d, EventKind::kEngageRefused, "camera_stale"));
  EXPECT_EQ(sup.counters().engage_refused, 1u);

  // Over the cap, with the brake pressed: refused, reasons listed.
  Supervisor sup2;
  SupervisorInput fast = healthy_input(0, 20.0);
  fast.op.engage = fast.op.brake_pressed = true;
  const SupervisorDecision d2 = sup2.step(fast);
  EXPECT_TRUE(has_event(d2, EventKind::kEngageRefused, "over_speed_cap"));
  EXPECT_TRUE(has_event(d2, EventKind::kEngageRefused, "brake_pressed"));
}

TEST(SupSupervisor, BrakeDisengagesInTheSameTickAndHoldingEngageDoesNotReEngage) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.op.engage = true;  // button still held
  in.op.brake_pressed = true;
  const SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kDisengaged);
  EXPECT_TRUE(has_event(d, EventKind::kOperatorTakeover, "brake"));
  EXPECT_EQ(sup.counters().operator_takeovers, 1u);
  for (int i = 0; i < 50; ++i) {
    SupervisorInput held = healthy_input(k++, 5.0);
    held.op.engage = true;
    EXPECT_EQ(sup.step(held).state, State::kDisengaged) << "needs a new press";
  }
}

TEST(SupSupervisor, GasOverridesLongitudinalSteerTorqueOverridesLateral) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.op.gas_pressed = true;
  SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kOverriding);
  EXPECT_FALSE(d.longitudinal_active);
  EXPECT_TRUE(d.lateral_active);
  EXPECT_EQ(sup.gate(d, {1.5, 0.02}).accel_mps2, 0.0) << "driver's pedal acts";

  in = healthy_input(k++, 5.0);
  in.op.steer_torque_nm = -3.0;
  d = sup.step(in);
  EXPECT_EQ(d.state, State::kOverriding);
  EXPECT_TRUE(d.longitudinal_active);
  EXPECT_FALSE(d.lateral_active);
  EXPECT_EQ(sup.gate(d, {1.0, 0.02}).curvature_1pm, 0.0);

  d = sup.step(healthy_input(k++, 5.0));
  EXPECT_EQ(d.state, State::kEngaged) << "override ends, engagement continues";
}

TEST(SupSupervisor, CapsLimitTheTargetAndForbidPositiveAccelAboveThem) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.zone_speed_cap_mps = 3.0;
  SupervisorDecision d = sup.step(in);
  EXPECT_DOUBLE_EQ(d.target_speed_mps, 3.0);
  EXPECT_EQ(d.caps.binding, CapSource::kZone);
  EXPECT_EQ(d.accel.max_mps2, 0.0) << "5 m/s is over the 3 m/s cap";
  EXPECT_TRUE(has_event(d, EventKind::kSpeedCapApplied, "zone"));
  EXPECT_EQ(sup.counters().speed_cap_applied, 1u);

  in = healthy_input(k++, 5.0);
  in.path_curvature_1pm = 0.125;  // hairpin: cap sqrt(24) ~ 4.9 m/s
  d = sup.step(in);
  EXPECT_NEAR(d.target_speed_mps, std::sqrt(24.0), 1e-9);
  EXPECT_EQ(d.caps.binding, CapSource::kCurvature);
  EXPECT_EQ(d.accel.max_mps2, 0.0);

  in = healthy_input(k++, 5.0);
  in.path_curvature_1pm = 0.125;
  in.path_curvature_distance_m = 9.0;  // the hairpin 9 m ahead: -2 + sqrt(4 + 24 + 4 * 7) ~ 5.5 m/s
  d = sup.step(in);
  EXPECT_NEAR(d.caps.curvature_mps, -2.0 + std::sqrt(56.0), 1e-9);
  EXPECT_EQ(d.accel.max_mps2, 2.0) << "5 m/s is under the preview cap";


  d = sup.step(healthy_input(k++, 5.0));
  EXPECT_TRUE(has_event(d, EventKind::kSpeedCapReleased));
  EXPECT_EQ(d.accel.max_mps2, 2.0);
}

TEST(SupSupervisor, ObstacleInsideTheStopDistanceBrakesAtTheEmergencyLimit) {
  Supervisor sup;
  int k = engage(sup, 10.0);
  SupervisorInput in = healthy_input(k++, 10.0);
  in.obstacle_distance_m = 12.0;  // required at 10 m/s: 19 m
  SupervisorDecision d = sup.step(in);
  ASSERT_TRUE(d.forced_accel_mps2.has_value());
  EXPECT_EQ(*d.forced_accel_mps2, sup.limits().accel.emergency_decel_mps2);
  EXPECT_EQ(sup.gate(d, {2.0, 0.0}).accel_mps2, -6.0);
  EXPECT_TRUE(has_event(d, EventKind::kEmergencyBrakeStart));
  EXPECT_EQ(sup.counters().emergency_brakes, 1u);
  EXPECT_EQ(d.state, State::kEngaged) << "an intervention, not a disengagement";

  in = healthy_input(k++, 10.0);
  in.obstacle_distance_m = 16.0;  // still moving: stays latched
  d = sup.step(in);
  EXPECT_EQ(d.forced_accel_mps2, sup.limits().accel.emergency_decel_mps2);

  in = healthy_input(k++, 0.0);
  in.obstacle_distance_m = 16.0;
  d = sup.step(in);
  EXPECT_TRUE(has_event(d, EventKind::kEmergencyBrakeEnd));
  EXPECT_EQ(d.forced_accel_mps2, sup.limits().accel.accel_min_mps2) << "standstill hold";
  EXPECT_EQ(sup.gate(d, {1.0, 0.0}).accel_mps2, sup.limits().accel.accel_min_mps2);

  in = healthy_input(k++, 0.0);
  in.obstacle_distance_m = 16.0 + sup.limits().stop.restart_clearance_m;  // obstacle moved
  d = sup.step(in);
  EXPECT_TRUE(has_event(d, EventKind::kStandstillHoldReleased));
  EXPECT_FALSE(d.forced_accel_mps2.has_value());
  EXPECT_EQ(d.caps.binding, CapSource::kStopDistance);
  EXPECT_NEAR(d.caps.effective_mps, stop_cap_speed_mps(18.0, sup.limits().stop), 1e-9);
  EXPECT_EQ(d.accel.max_mps2, sup.limits().accel.accel_max_mps2) << "standing, far under the cap";

  // Closing in: under the stop cap but within approach_band of it -> no positive acceleration.
  const double cap20 = stop_cap_speed_mps(20.0, sup.limits().stop);
  in = healthy_input(k++, cap20 - 0.5 * sup.limits().stop.approach_band_mps);
  in.obstacle_distance_m = 20.0;
  d = sup.step(in);
  EXPECT_EQ(d.caps.binding, CapSource::kStopDistance);
  EXPECT_EQ(d.accel.max_mps2, 0.0) << "within the approach band of a binding stop cap";
  in = healthy_input(k++, cap20 - 2.0 * sup.limits().stop.approach_band_mps);
  in.obstacle_distance_m = 20.0;
  d = sup.step(in);
  EXPECT_EQ(d.accel.max_mps2, sup.limits().accel.accel_max_mps2) << "well under the cap";
  EXPECT_LT(d.caps.effective_mps, max_speed_to_stop_within_mps(18.0, sup.limits().stop)) << "the cap plans gentler";
  EXPECT_EQ(sup.counters().emergency_brakes, 1u);
}

TEST(SupSupervisor, SoftFaultTakeoverRequestThenMinimalRiskStopThenDisengaged) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.nets.target_speed_mps = std::nan("");
  SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kSoftDisabling);
  EXPECT_TRUE(d.takeover_request);
  EXPECT_TRUE(has_event(d, EventKind::kTakeoverRequest, "speed_net_nonfinite"));
  EXPECT_DOUBLE_EQ(d.target_speed_mps, 8.0) << "last valid target held";
  EXPECT_EQ(d.accel.max_mps2, 0.0);

  // The fault clears, yet the countdown runs out: no automatic recovery.
  const int request_ticks = sup.limits().takeover.takeover_request_ticks;
  for (int i = 1; i < request_ticks; ++i) {
    d = sup.step(healthy_input(k++, 5.0));
    ASSERT_EQ(d.state, State::kSoftDisabling) << i;
  }
  d = sup.step(healthy_input(k++, 5.0));
  EXPECT_EQ(d.state, State::kMinimalRiskStop);
  EXPECT_TRUE(has_event(d, EventKind::kMinimalRiskStop, "soft"));
  ASSERT_TRUE(d.forced_accel_mps2.has_value());
  EXPECT_LT(*d.forced_accel_mps2, 0.0);

  d = sup.step(healthy_input(k++, 0.05));
  EXPECT_EQ(d.state, State::kDisengaged);
  EXPECT_TRUE(has_event(d, EventKind::kStateChanged, "(standstill)"));
  EXPECT_EQ(sup.counters().soft_disables, 1u);
  EXPECT_EQ(sup.counters().minimal_risk_stops, 1u);
  EXPECT_EQ(sup.counters().operator_takeovers, 0u);
}

TEST(SupSupervisor, CriticalFaultStopsAtOnceAndUpgradesASoftStop) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.bus.heartbeat_age_s = 1.0;
  SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kMinimalRiskStop);
  EXPECT_TRUE(has_event(d, EventKind::kMinimalRiskStop, "critical"));

  SupervisorLimits quick;
  quick.takeover.takeover_request_ticks = 2;
  Supervisor soft(quick);
  k = engage(soft, 5.0);
  in = healthy_input(k++, 5.0);
  in.nets.curvature_stamp_s = -10.0;  // lateral output late: soft
  soft.step(in);
  soft.step(healthy_input(k++, 5.0));
  d = soft.step(healthy_input(k++, 5.0));
  ASSERT_EQ(d.state, State::kMinimalRiskStop);
  in = healthy_input(k++, 5.0);
  in.second_speed_mps = std::nan("");
  for (int i = 0; i < 25; ++i) {
    in = healthy_input(k++, 5.0);
    in.second_speed_mps = std::nan("");
    d = soft.step(in);
    if (has_event(d, EventKind::kMinimalRiskStop, "upgraded")) break;
  }
  EXPECT_TRUE(has_event(d, EventKind::kMinimalRiskStop, "upgraded"));
}

TEST(SupSupervisor, GasDuringTakeoverRequestIsATakeover) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.nets.speed_stamp_s = -1.0;  // speed net output late
  EXPECT_EQ(sup.step(in).state, State::kSoftDisabling);
  in = healthy_input(k++, 5.0);
  in.op.gas_pressed = true;
  const SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kDisengaged);
  EXPECT_TRUE(has_event(d, EventKind::kOperatorTakeover, "gas"));
}

TEST(SupSupervisor, NonFiniteProposalIsReplacedAndBecomesACriticalFault) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorDecision d = sup.step(healthy_input(k++, 5.0));
  const ActuatorCommand out = sup.gate(d, {std::nan(""), 0.01});
  EXPECT_TRUE(std::isfinite(out.accel_mps2));
  EXPECT_EQ(sup.counters().commands_replaced, 1u);
  d = sup.step(healthy_input(k++, 5.0));
  EXPECT_TRUE(d.faults.test(Fault::kControllerNonFinite));
  EXPECT_TRUE(has_event(d, EventKind::kCommandReplaced));
  EXPECT_EQ(d.state, State::kMinimalRiskStop);
}

TEST(SupSupervisor, BadTimeAndBadStateAreCriticalFaults) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k - 5, 5.0);  // time went backwards
  SupervisorDecision d = sup.step(in);
  EXPECT_TRUE(d.faults.test(Fault::kTimeInvalid));
  EXPECT_EQ(d.state, State::kMinimalRiskStop);

  Supervisor sup2;
  k = engage(sup2, 5.0);
  in = healthy_input(k++, 5.0);
  in.vehicle.speed_mps = std::nan("");
  d = sup2.step(in);
  EXPECT_TRUE(d.faults.test(Fault::kVehicleStateInvalid));
  EXPECT_TRUE(std::isfinite(d.target_speed_mps));
  EXPECT_TRUE(std::isfinite(d.curvature_limit_1pm));

  Supervisor sup3;
  in = healthy_input(0, 5.0);
  in.obstacle_distance_m = std::nan("");
  d = sup3.step(in);
  EXPECT_TRUE(d.faults.test(Fault::kScenarioInputInvalid));
  EXPECT_TRUE(d.stop.inside) << "unknown obstacle distance is treated as blocked";

  Supervisor sup4;
  in = healthy_input(0, 5.0);
  in.path_curvature_1pm = 0.125;
  in.path_curvature_distance_m = -1.0;  // a curve behind the car: a bad scenario input
  d = sup4.step(in);
  EXPECT_TRUE(d.faults.test(Fault::kScenarioInputInvalid));
  EXPECT_NEAR(d.caps.curvature_mps, std::sqrt(24.0), 1e-9) << "treated as under the car";
}

TEST(SupSupervisor, FaultRaisedAndClearedEvents) {
  Supervisor sup;
  SupervisorInput in = healthy_input(0, 5.0);
  in.bus.vehicle_msg_age_s = 1.0;
  EXPECT_TRUE(has_event(sup.step(in), EventKind::kFaultRaised, "vehicle_msg_timeout"));
  EXPECT_TRUE(has_event(sup.step(healthy_input(1, 5.0)), EventKind::kFaultCleared,
                        "vehicle_msg_timeout"));
  EXPECT_TRUE(sup.step(healthy_input(2, 5.0)).events.empty()) << "steady ticks emit nothing";
}

TEST(SupSupervisor, DeterministicForTheSameInputs) {
  Supervisor a, b;
  for (int k = 0; k < 400; ++k) {
    SupervisorInput in = healthy_input(k, 5.0 + 0.01 * k);
    in.op.engage = k == 20;
    in.obstacle_distance_m = k > 200 ? 40.0 - 0.15 * (k - 200) : kNoObstacle_m;
    const SupervisorDecision da = a.step(in), db = b.step(in);
    ASSERT_EQ(da.state, db.state);
    ASSERT_EQ(da.events.size(), db.events.size());
    const ActuatorCommand ca = a.gate(da, {1.0, 0.01}), cb = b.gate(db, {1.0, 0.01});
    ASSERT_EQ(ca.accel_mps2, cb.accel_mps2);
  }
  EXPECT_EQ(a.counters().emergency_brakes, b.counters().emergency_brakes);
  EXPECT_EQ(a.counters().emergency_brakes, 1u);
}

TEST(SupSupervisor, EventKindNamesAreDistinct) {
  std::set<std::string_view> names;
  for (int k = 0; k <= static_cast<int>(EventKind::kLast); ++k) {
    names.insert(event_kind_name(static_cast<EventKind>(k)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(EventKind::kLast) + 1);
  EXPECT_EQ(event_kind_name(static_cast<EventKind>(200)), "unknown");
}

}  // namespace
}  // namespace sp::sup
