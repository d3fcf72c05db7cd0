// Supervisor facade: wiring of checks, state machine, events and counters.
#include "supervisor/supervisor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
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
  in.path_curvature_1pm = 0.125;  // hairpin: cap sqrt(2.5 * 8) ~ 4.5 m/s
  d = sup.step(in);
  EXPECT_NEAR(d.target_speed_mps, std::sqrt(20.0), 1e-9);
  EXPECT_EQ(d.caps.binding, CapSource::kCurvature);
  EXPECT_EQ(d.accel.max_mps2, 0.0);

  in = healthy_input(k++, 5.0);
  in.path_curvature_1pm = 0.125;
  in.path_curvature_distance_m = 9.0;  // the hairpin 9 m ahead: -2 + sqrt(4 + 20 + 4 * 7) ~ 5.2 m/s
  d = sup.step(in);
  EXPECT_NEAR(d.caps.curvature_mps, -2.0 + std::sqrt(52.0), 1e-9);
  EXPECT_EQ(d.accel.max_mps2, 2.0) << "5 m/s is under the preview cap";


  // Released once the request has stayed under the cap for cap_release_hold_s (0.5 s).
  int released_after = 0;
  for (; released_after < 100; ++released_after) {
    d = sup.step(healthy_input(k++, 5.0));
    if (has_event(d, EventKind::kSpeedCapReleased)) break;
  }
  EXPECT_EQ(released_after + 1, 50);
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

  // Closing in: under the stop cap but within approach_band of it -> no positive acceleration,
  // and braking along the cap's barrier bound (here -1.0 m/s^2: the cap falls at 1.5 m/s^2
  // under a car at 6 m/s).
  const double cap20 = stop_cap_speed_mps(20.0, sup.limits().stop);
  const double v_close = cap20 - 0.5 * sup.limits().stop.approach_band_mps;
  in = healthy_input(k++, v_close);
  in.obstacle_distance_m = 20.0;
  d = sup.step(in);
  EXPECT_EQ(d.caps.binding, CapSource::kStopDistance);
  EXPECT_LT(d.accel.max_mps2, 0.0) << "within the approach band of a binding stop cap";
  EXPECT_DOUBLE_EQ(d.accel.max_mps2, stop_cap_accel_bound_mps2(v_close, 20.0, sup.limits().stop));
  EXPECT_DOUBLE_EQ(sup.gate(d, {0.5, 0.0}).accel_mps2, d.accel.max_mps2) << "the gate brakes, not only stops accelerating";
  EXPECT_DOUBLE_EQ(sup.gate(d, {-3.0, 0.0}).accel_mps2, -3.0) << "harder braking passes";
  // At rest 0.2 m short of the margin's end the bound would allow accelerating: the band still says 0.
  in = healthy_input(k++, 0.0);
  in.obstacle_distance_m = sup.limits().stop.margin_m + 0.2;
  d = sup.step(in);
  EXPECT_EQ(d.accel.max_mps2, 0.0);
  in = healthy_input(k++, cap20 - 2.0 * sup.limits().stop.approach_band_mps);
  in.obstacle_distance_m = 20.0;
  d = sup.step(in);
  EXPECT_GT(d.accel.max_mps2, 0.0) << "well under the cap";
  EXPECT_DOUBLE_EQ(d.accel.max_mps2, std::min(sup.limits().accel.accel_max_mps2,
                                              stop_cap_accel_bound_mps2(in.vehicle.speed_mps, 20.0, sup.limits().stop)))
      << "the barrier bound is in force at every distance";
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
  quick.takeover.soft_disable_jerk_mps3 = 100.0;  // validate(): the ramp fits the countdown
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
  EXPECT_NEAR(d.caps.curvature_mps, std::sqrt(20.0), 1e-9) << "treated as under the car";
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

// --- liveness --------------------------------------------------------------------------------

// The cone that never moves: the car stops short of it (stop cap, then standing) and, before the
// liveness bound, stood engaged forever. Now the bound ends in a takeover request.
TEST(SupSupervisor, StandingEngagedBeyondTheLivenessBoundRequestsTakeover) {
  Supervisor sup;
  test::Plant plant;
  plant.speed_mps = 6.0;
  const int k0 = engage(sup, 6.0);
  test::Injector cone;
  cone.inputs = [&](int, SupervisorInput& in) { in.obstacle_distance_m = 30.0 - plant.distance_m; };
  const double bound_s = sup.limits().liveness.standstill_timeout_s;
  const auto trace = test::run_loop(sup, plant, k0, static_cast<int>((bound_s + 15.0) / 0.01), cone);
  int first_standing = -1, request = -1;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    if (first_standing < 0 && trace[i].true_speed_mps <= 0.1) first_standing = static_cast<int>(i);
    if (request < 0 && trace[i].d.takeover_request) request = static_cast<int>(i);
  }
  ASSERT_GE(first_standing, 0);
  ASSERT_GE(request, 0) << "stood engaged forever";
  const double waited_s = (request - first_standing) * 0.01;
  EXPECT_GE(waited_s, bound_s - 0.011);  // the standing tick itself counts
  EXPECT_LT(waited_s, bound_s + 0.05);
  const SupervisorDecision& d = trace[static_cast<std::size_t>(request)].d;
  EXPECT_TRUE(d.faults.test(Fault::kStandstillTimeout));
  EXPECT_TRUE(has_event(d, EventKind::kStandstillTimeout));
  EXPECT_EQ(sup.counters().standstill_timeouts, 1u);
  EXPECT_LT(plant.distance_m, 30.0 - sup.limits().stop.margin_m + 0.3) << "stopped short of the cone";
  EXPECT_EQ(trace.back().d.state, State::kDisengaged) << "countdown, then the stop ends at standstill";
}

// The longest legitimate wait of the simulator's scenarios (barrier: 2 s closing + 10 s closed
// + 2 s opening) stays engaged and drives on.
TEST(SupSupervisor, ABarrierWaitShorterThanTheBoundStaysEngaged) {
  Supervisor sup;
  test::Plant plant;
  plant.speed_mps = 6.0;
  const int k0 = engage(sup, 6.0);
  int standing_since = -1;
  test::Injector barrier;
  barrier.inputs = [&](int k, SupervisorInput& in) {
    if (standing_since < 0 && plant.speed_mps <= 0.1) standing_since = k;
    const bool open = standing_since >= 0 && k - standing_since > 1400;  // 14 s
    in.obstacle_distance_m = open ? kNoObstacle_m : 30.0 - plant.distance_m;
  };
  // 30 s: ~11 s braking along the stop cap to standstill, the 14 s wait, driving on.
  const auto trace = test::run_loop(sup, plant, k0, 3000, barrier);
  ASSERT_GE(standing_since, 0);
  for (const auto& r : trace) EXPECT_FALSE(r.d.faults.test(Fault::kStandstillTimeout));
  EXPECT_EQ(trace.back().d.state, State::kEngaged);
  EXPECT_GT(plant.speed_mps, 3.0) << "drove on";
  EXPECT_GT(trace[static_cast<std::size_t>(standing_since - k0 + 1000)].d.standing_engaged_s, 9.9);
}

// --- defects found in review -------------------------------------------------------------------

// Regression: gas while the fault that raised the takeover request was still active did not
// take over (select_trigger ranked the fault first).
TEST(SupSupervisor, GasTakesOverWhileTheFaultIsStillActive) {
  Supervisor sup;
  int k = engage(sup, 5.0);
  SupervisorInput in = healthy_input(k++, 5.0);
  in.nets.speed_stamp_s = -1.0;  // stays late
  ASSERT_EQ(sup.step(in).state, State::kSoftDisabling);
  in = healthy_input(k++, 5.0);
  in.nets.speed_stamp_s = -1.0;
  in.op.gas_pressed = true;
  SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.state, State::kDisengaged);
  EXPECT_TRUE(has_event(d, EventKind::kOperatorTakeover, "gas"));

  Supervisor crit;  // critical fault, minimal-risk stop, gas
  k = engage(crit, 5.0);
  in = healthy_input(k++, 5.0);
  in.bus.heartbeat_age_s = 1.0;
  ASSERT_EQ(crit.step(in).state, State::kMinimalRiskStop);
  in.t_s += 0.01;
  in.op.gas_pressed = true;
  EXPECT_EQ(crit.step(in).state, State::kDisengaged);
  EXPECT_EQ(crit.counters().operator_takeovers, 1u);
}

// Regression: late network outputs were used (only NaN / out-of-range ones were held).
TEST(SupSupervisor, LateNetworkOutputsAreHeldAtTheLastValidValue) {
  Supervisor sup;
  int k = engage(sup, 5.0);  // target 8 m/s, curvature 0.01
  SupervisorInput in = healthy_input(k++, 5.0, 3.0);
  in.nets.curvature_1pm = -0.05;
  in.nets.speed_stamp_s -= 1.0;
  in.nets.curvature_stamp_s -= 1.0;
  const SupervisorDecision d = sup.step(in);
  EXPECT_TRUE(d.faults.test(Fault::kSpeedNetLate) && d.faults.test(Fault::kLateralNetLate));
  EXPECT_DOUBLE_EQ(d.target_speed_mps, 8.0) << "held, not the late 3 m/s";
  EXPECT_DOUBLE_EQ(d.target_curvature_1pm, 0.01) << "held, not the late -0.05";
}

// Regression: entering SoftDisabling clamped the command from +accel to 0 in one tick (soft stops
// measured 6.0-6.7 m/s^3 against the 2.5 m/s^3 profile). Now positive accel is taken away at the
// soft-disable jerk and the soft minimal-risk stop ramps from there: closed loop, every gated
// step of the stop is within 2.5 m/s^3.
TEST(SupSupervisor, SoftStopFromAcceleratingStaysWithinTheSoftJerk) {
  Supervisor sup;
  test::Plant plant;
  plant.speed_mps = 3.0;
  const int k0 = engage(sup, 3.0);
  test::Injector stall;  // camera stall 1 s in, while accelerating toward 8 m/s
  stall.inputs = [&](int k, SupervisorInput& in) {
    if (k >= k0 + 100) in.frame = test::camera_frame(k0 + 100);
  };
  const auto trace = test::run_loop(sup, plant, k0, 1500, stall);
  const SupervisorLimits& l = sup.limits();
  double worst = 0.0;
  bool saw_positive = false, saw_mrm = false;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    const auto& r = trace[i];
    const bool stopping = r.d.state == State::kSoftDisabling || r.d.state == State::kMinimalRiskStop;
    if (!stopping || !r.d.longitudinal_active) continue;
    saw_positive = saw_positive || trace[i - 1].cmd.accel_mps2 > 1.0;
    saw_mrm = saw_mrm || r.d.state == State::kMinimalRiskStop;
    if (r.d.state == State::kMinimalRiskStop || r.cmd.accel_mps2 == r.d.accel.max_mps2) {
      worst = std::max(worst, std::abs(r.cmd.accel_mps2 - trace[i - 1].cmd.accel_mps2));
    }
  }
  EXPECT_TRUE(saw_positive && saw_mrm);
  EXPECT_LE(worst, l.mrm.soft_jerk_mps3 * 0.01 + 1e-9) << "max step " << worst / 0.01 << " m/s^3";
  EXPECT_EQ(trace.back().d.state, State::kDisengaged);
}

// Regression: the cap events flapped (applied / released every 50-100 ms) at standstill when the
// obstacle distance dropped out for a few ticks.
TEST(SupSupervisor, CapEventsDoNotFlapWhenTheCapFlickers) {
  Supervisor sup;
  int k = engage(sup, 0.0);
  int applied = 0, released = 0;
  for (int i = 0; i < 300; ++i) {
    SupervisorInput in = healthy_input(k++, 0.0);
    in.obstacle_distance_m = (i / 5) % 2 == 0 ? 3.0 : kNoObstacle_m;  // 50 ms on, 50 ms off
    const SupervisorDecision d = sup.step(in);
    applied += has_event(d, EventKind::kSpeedCapApplied);
    released += has_event(d, EventKind::kSpeedCapReleased);
  }
  EXPECT_EQ(applied, 1);
  EXPECT_EQ(released, 0);
  for (int i = 0; i < 60; ++i) released += has_event(sup.step(healthy_input(k++, 0.0)), EventKind::kSpeedCapReleased);
  EXPECT_EQ(released, 1) << "released once the cap has stayed clear for cap_release_hold_s";
  EXPECT_EQ(sup.counters().speed_cap_applied, 1u);
}

// --- inputs that had no test ---------------------------------------------------------------------

TEST(SupSupervisor, NegativeOrInfiniteSpeedIsAVehicleStateFault) {
  for (const double bad : {-0.5, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    Supervisor sup;
    int k = engage(sup, 5.0);
    SupervisorInput in = healthy_input(k++, 5.0);
    in.vehicle.speed_mps = bad;
    in.second_speed_mps = 5.0;
    const SupervisorDecision d = sup.step(in);
    EXPECT_TRUE(d.faults.test(Fault::kVehicleStateInvalid)) << bad;
    EXPECT_EQ(d.state, State::kMinimalRiskStop) << bad;
    EXPECT_TRUE(std::isfinite(d.target_speed_mps) && std::isfinite(d.curvature_limit_1pm)) << bad;
    in.second_speed_mps = bad;  // neither source valid: the speed used is the ceiling
    in.t_s += 0.01;
    EXPECT_FALSE(sup.step(in).caps.effective_mps > kAbsoluteSpeedCeiling_mps) << bad;
  }
}

TEST(SupSupervisor, NaNTimeNaNDtTooLargeDtAndRepeatedTimeAreTimeFaults) {
  const double max_dt = TakeoverLimits{}.max_dt_s;
  struct Case {
    const char* what;
    double t_offset_s;
    double dt_s;
  };
  const Case cases[] = {
      {"NaN t_s", std::nan(""), 0.01},
      {"NaN dt", 0.0, std::nan("")},
      {"dt just above max", 0.0, max_dt + 1e-9},
      {"repeated t_s", -0.01, 0.01},
      {"infinite t_s", std::numeric_limits<double>::infinity(), 0.01},
  };
  for (const Case& c : cases) {
    Supervisor sup;
    int k = engage(sup, 5.0);
    SupervisorInput in = healthy_input(k, 5.0);
    in.t_s += c.t_offset_s;
    in.dt_s = c.dt_s;
    const SupervisorDecision d = sup.step(in);
    EXPECT_TRUE(d.faults.test(Fault::kTimeInvalid)) << c.what;
    EXPECT_EQ(d.state, State::kMinimalRiskStop) << c.what;
    EXPECT_TRUE(std::isfinite(d.t_s)) << c.what;
  }
  Supervisor ok;  // dt exactly at the maximum is fine
  int k = engage(ok, 5.0);
  SupervisorInput in = healthy_input(k, 5.0);
  in.dt_s = max_dt;
  EXPECT_FALSE(ok.step(in).faults.test(Fault::kTimeInvalid));
}

TEST(SupSupervisor, OperatorInputsDuringSoftDisablingAndMinimalRiskStop) {
  struct Case {
    const char* what;
    void (*press)(OperatorInput&);
    State from_soft, from_mrm;
    bool lateral;
  };
  const Case cases[] = {
      {"brake", [](OperatorInput& op) { op.brake_pressed = true; }, State::kDisengaged, State::kDisengaged, false},
      {"cancel", [](OperatorInput& op) { op.cancel = true; }, State::kDisengaged, State::kDisengaged, false},
      {"gas", [](OperatorInput& op) { op.gas_pressed = true; }, State::kDisengaged, State::kDisengaged, false},
      {"steer torque", [](OperatorInput& op) { op.steer_torque_nm = -3.0; }, State::kSoftDisabling,
       State::kMinimalRiskStop, false},
  };
  for (const Case& c : cases) {
    for (const bool critical : {false, true}) {
      Supervisor sup;
      int k = engage(sup, 5.0);
      SupervisorInput in = healthy_input(k++, 5.0);
      if (critical) in.bus.heartbeat_age_s = 1.0; else in.nets.speed_stamp_s = -1.0;
      ASSERT_EQ(sup.step(in).state, critical ? State::kMinimalRiskStop : State::kSoftDisabling);
      in.t_s += 0.01;
      c.press(in.op);
      const SupervisorDecision d = sup.step(in);
      EXPECT_EQ(d.state, critical ? c.from_mrm : c.from_soft) << c.what << (critical ? " in MRM" : " in SD");
      EXPECT_EQ(d.lateral_active, c.lateral) << c.what;
      if (d.state != State::kDisengaged) {
        EXPECT_TRUE(d.longitudinal_active && d.takeover_request) << c.what << ": still braking";
        EXPECT_EQ(sup.gate(d, {0.0, 0.2}).curvature_1pm, 0.0) << "the driver steers";
      } else {
        EXPECT_EQ(sup.counters().operator_takeovers, 1u) << c.what;
      }
    }
  }
}

}  // namespace
}  // namespace sp::sup
