// The swept-path guard in the Supervisor (cap, emergency brake, takeover request, events), the
// lateral source it switches and lane tracking. Geometry: path_guard_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "corridor_fixtures.h"
#include "support/harness.h"
#include "supervisor/stop_distance.h"
#include "supervisor/supervisor.h"

namespace sp::sup {
namespace {

using test::cones;
using test::healthy_input;
using test::on_arc;
using test::straight_corridor;

const PathGuardLimits kLimits{};

// --- in the supervisor -----------------------------------------------------------------------

/// Healthy input plus a fresh straight corridor (half width 2.0 m) and an obstacle report.
SupervisorInput guarded_input(int tick, double speed_mps, double curvature_1pm,
                              std::initializer_list<ObstacleReport> obstacles = {}) {
  SupervisorInput in = healthy_input(tick, speed_mps);
  in.nets.curvature_1pm = curvature_1pm;
  in.corridor = straight_corridor(2.0, -3.0, 64, 0.0, in.t_s);
  in.obstacles = cones(obstacles, in.t_s);
  return in;
}

bool has_event(const SupervisorDecision& d, EventKind k, std::string_view part = "") {
  return std::any_of(d.events.begin(), d.events.end(), [&](const Event& e) {
    return e.kind == k && e.detail.find(part) != std::string::npos;
  });
}

int engage_guarded(Supervisor& sup, double v) {
  int tick = 0;
  for (; tick < 10; ++tick) sup.step(guarded_input(tick, v, 0.0));
  SupervisorInput in = guarded_input(tick++, v, 0.0);
  in.op.engage = true;
  EXPECT_EQ(sup.step(in).state, State::kEngaged);
  return tick;
}

TEST(SupPathGuardInSupervisor, DriftOutOfTheCorridorInsideTheStopDistanceBrakesAndRequestsTakeover) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  // A wrong lateral network: 0.03 1/m on a straight lane leaves it at s ~ 7.0 m, inside the
  // 8 m the command is assumed to persist at 8 m/s (1 s); the car needs 8 * 0.5 + 64 / 8 + 1.5
  // = 13.5 m to stop.
  const SupervisorDecision d = sup.step(guarded_input(k++, 8.0, 0.03));
  EXPECT_EQ(d.path.conflict, PathConflictKind::kCorridorExit);
  EXPECT_NEAR(d.path.conflict_s_m, 7.0, 0.5);
  EXPECT_TRUE(d.faults.test(Fault::kSweptPathConflict));
  EXPECT_EQ(d.state, State::kSoftDisabling);
  EXPECT_TRUE(d.takeover_request);
  EXPECT_TRUE(d.stop.inside);
  EXPECT_EQ(d.forced_accel_mps2.value_or(0.0), sup.limits().accel.emergency_decel_mps2);
  EXPECT_TRUE(has_event(d, EventKind::kPathConflict, "corridor_exit s_m="));
  EXPECT_TRUE(has_event(d, EventKind::kTakeoverRequest, "swept_path_conflict"));
  EXPECT_EQ(sup.counters().path_conflicts, 1u);
  EXPECT_EQ(d.caps.binding, CapSource::kSweptPath);
}

TEST(SupPathGuardInSupervisor, AFarConflictOnlyCapsTheSpeedToStopShortOfIt) {
  Supervisor sup;
  int k = engage_guarded(sup, 3.0);
  // 0.03 1/m at 3 m/s: exit at s ~ 7.0 m, beyond required(3) + 1 m = 5.1 m, but inside the
  // 8 m the command persists at the requested 8 m/s (1 s).
  const SupervisorDecision d = sup.step(guarded_input(k++, 3.0, 0.03));
  EXPECT_EQ(d.path.conflict, PathConflictKind::kCorridorExit);
  EXPECT_FALSE(d.faults.any());
  EXPECT_EQ(d.state, State::kEngaged);
  EXPECT_EQ(d.caps.binding, CapSource::kSweptPath);
  EXPECT_NEAR(d.target_speed_mps, stop_cap_speed_mps(d.path.conflict_s_m, sup.limits().stop), 1e-9);
  EXPECT_LT(d.target_speed_mps, 5.0);
  EXPECT_FALSE(d.stop.inside);
}

TEST(SupPathGuardInSupervisor, ConeOnTheCommandedArcInClosedLoopStopsShortAndRequestsTakeover) {
  // Closed loop: the network steers 0.05 1/m toward a cone on that arc 25 m ahead. The car
  // (starting at 6 m/s) must stop before touching it and raise the takeover request.
  Supervisor sup;
  test::Plant plant;
  plant.speed_mps = 6.0;
  const double k_net = 0.05;
  const Point2 cone = on_arc(k_net, 25.0);
  double travelled_at_request = -1.0;
  int tick = 0;
  auto frame_input = [&](int t) {
    // The cone in the vehicle frame: the car has driven plant.distance_m along the same arc.
    const double s = plant.distance_m, th = k_net * s;
    const Point2 car = on_arc(k_net, s);
    const double dx = cone.x_m - car.x_m, dy = cone.y_m - car.y_m;
    SupervisorInput in = healthy_input(t, plant.speed_mps);
    in.nets.curvature_1pm = k_net;
    in.obstacles = cones({{dx * std::cos(th) + dy * std::sin(th), -dx * std::sin(th) + dy * std::cos(th), 0.2}}, in.t_s);
    return in;
  };
  for (; tick < 10; ++tick) sup.step(frame_input(tick));
  SupervisorInput in = frame_input(tick++);
  in.op.engage = true;
  ASSERT_EQ(sup.step(in).state, State::kEngaged);
  int touching_ticks = 0;
  for (int i = 0; i < 1500; ++i, ++tick) {
    const SupervisorInput now = frame_input(tick);
    const SupervisorDecision d = sup.step(now);
    if (d.takeover_request && travelled_at_request < 0) travelled_at_request = plant.distance_m;
    const ActuatorCommand cmd = sup.gate(d, test::simple_controller(d, plant.speed_mps));
    plant.step(d.longitudinal_active ? cmd.accel_mps2 : 0.0);
    // Touching now (with the clearance): the footprint as it stands.
    touching_ticks += predict_swept_path(k_net, 0.0, &now.obstacles, nullptr, kLimits).conflict ==
                      PathConflictKind::kObstacle;
  }
  EXPECT_EQ(plant.speed_mps, 0.0);
  EXPECT_GT(travelled_at_request, 0.0) << "takeover requested";
  EXPECT_EQ(touching_ticks, 0) << "the footprint never came within the clearance of the cone";
  EXPECT_LT(plant.distance_m, 25.0 - 2.15 - 0.4);
  EXPECT_GE(sup.counters().path_conflicts, 1u);
}

TEST(SupPathGuardInSupervisor, InputsAreRequiredOnceSeenOrWhenConfigured) {
  Supervisor sup;
  int k = 0;
  SupervisorDecision d = sup.step(healthy_input(k++, 5.0));
  EXPECT_FALSE(d.path.corridor_checked || d.path.obstacles_checked);
  EXPECT_FALSE(d.faults.any()) << "a car without a map: guard unavailable, no fault";
  d = sup.step(guarded_input(k++, 5.0, 0.0));
  EXPECT_TRUE(d.path.corridor_checked && d.path.obstacles_checked);
  EXPECT_FALSE(d.faults.any());
  // The corridor stops coming (stale: same stamp) and the obstacles vanish: faults now.
  SupervisorInput stale = guarded_input(k++, 5.0, 0.0);
  for (int i = 0; i < 30; ++i) {
    stale = guarded_input(k++, 5.0, 0.0);
    stale.corridor.stamp_s = 0.01;
    stale.obstacles.valid = false;
    d = sup.step(stale);
  }
  EXPECT_TRUE(d.faults.test(Fault::kCorridorInputInvalid));
  EXPECT_TRUE(d.faults.test(Fault::kObstaclesInputInvalid));
  EXPECT_FALSE(d.path.corridor_checked);

  SupervisorLimits required;
  required.path.corridor_required = true;
  Supervisor strict(required);
  d = strict.step(healthy_input(0, 5.0));
  EXPECT_TRUE(d.faults.test(Fault::kCorridorInputInvalid));
  EXPECT_FALSE(d.faults.test(Fault::kObstaclesInputInvalid));
  SupervisorInput press = healthy_input(1, 5.0);
  press.op.engage = true;
  EXPECT_TRUE(has_event(strict.step(press), EventKind::kEngageRefused, "corridor_input_invalid"));
}

TEST(SupPathGuardInSupervisor, OverriddenWheelPredictsAlongTheMeasuredCurvature) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  SupervisorInput in = guarded_input(k++, 8.0, 0.02);  // the network would drift out...
  in.op.steer_torque_nm = 3.0;                       // ...but the driver holds the lane
  in.vehicle.curvature_1pm = 0.0;
  SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.path.conflict, PathConflictKind::kNone);
  EXPECT_EQ(d.state, State::kOverriding);
  in = guarded_input(k++, 8.0, 0.0);
  in.op.steer_torque_nm = 3.0;
  in.vehicle.curvature_1pm = -0.05;  // the driver steers out of the lane
  d = sup.step(in);
  EXPECT_EQ(d.path.conflict, PathConflictKind::kCorridorExit);
  EXPECT_DOUBLE_EQ(d.path.curvature_1pm, -0.05);
}

// --- lateral source and lane tracking ----------------------------------------------------------


TEST(SupPathGuardInSupervisor, ANetworkThatSteeredIntoAConflictLosesTheWheelToTheFallbackUntilDisengaged) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  // 0.5 m left of the lane centre and steering further left: the footprint leaves at ~4.5 m
  // and is beyond any recovery's reach after the hold (1.6 m).
  SupervisorInput in = guarded_input(k++, 8.0, 0.03);
  in.corridor = straight_corridor(2.0, -3.0, 64, -0.5, in.t_s);
  in.fallback_curvature_1pm = -0.002;  // the map-path follower holds the lane
  SupervisorDecision d = sup.step(in);
  EXPECT_TRUE(d.faults.test(Fault::kSweptPathConflict));
  EXPECT_EQ(d.lateral_source, LateralSource::kFallback);
  EXPECT_DOUBLE_EQ(d.target_curvature_1pm, -0.002);
  EXPECT_TRUE(has_event(d, EventKind::kLateralSourceChanged, "network->fallback (steering_conflict)"));
  // Along the fallback there is no conflict, yet the network does not get the wheel back.
  for (int i = 0; i < 50; ++i) {
    in = guarded_input(k++, 8.0, 0.03);
    in.fallback_curvature_1pm = 0.0;
    d = sup.step(in);
    EXPECT_EQ(d.lateral_source, LateralSource::kFallback);
    EXPECT_EQ(d.path.conflict, PathConflictKind::kNone);
    EXPECT_DOUBLE_EQ(d.path.curvature_1pm, 0.0) << "the guard predicts along what steers";
  }
  EXPECT_EQ(d.state, State::kSoftDisabling);
  EXPECT_TRUE(d.takeover_request);
  // The operator brakes: disengaged, and a fresh engage trusts the network again.
  in = guarded_input(k++, 8.0, 0.0);
  in.op.brake_pressed = true;
  d = sup.step(in);
  EXPECT_EQ(d.state, State::kDisengaged);
  for (int i = 0; i < 5; ++i) sup.step(guarded_input(k++, 8.0, 0.0));
  in = guarded_input(k++, 8.0, 0.001);
  in.fallback_curvature_1pm = 0.0;
  in.op.engage = true;
  d = sup.step(in);
  EXPECT_EQ(d.state, State::kEngaged);
  EXPECT_EQ(d.lateral_source, LateralSource::kNetwork);
  EXPECT_DOUBLE_EQ(d.target_curvature_1pm, 0.001);
}

TEST(SupPathGuardInSupervisor, DisengagedAConflictingNetworkIsNotLatchedAndTheSourceDoesNotFlap) {
  Supervisor sup;
  for (int k = 0; k < 50; ++k) {
    SupervisorInput in = guarded_input(k, 8.0, k % 2 == 0 ? 0.03 : 0.0);  // the operator drives
    in.fallback_curvature_1pm = 0.0;
    const SupervisorDecision d = sup.step(in);
    ASSERT_EQ(d.state, State::kDisengaged);
    ASSERT_EQ(d.lateral_source, LateralSource::kNetwork) << "tick " << k;
    ASSERT_FALSE(has_event(d, EventKind::kLateralSourceChanged)) << "tick " << k;
  }
}

TEST(SupPathGuardInSupervisor, WithAFallbackARecoverableConflictNeitherCapsNorRequests) {
  // The drift of DriftOutOfTheCorridor... (exit at ~7 m), with a fallback that could still
  // bring the car back after the hold: the network keeps the wheel, nothing is capped.
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  SupervisorInput in = guarded_input(k++, 8.0, 0.03);
  in.fallback_curvature_1pm = 0.0;
  const SupervisorDecision d = sup.step(in);
  EXPECT_EQ(d.path.conflict, PathConflictKind::kCorridorExit);
  EXPECT_TRUE(d.path.recoverable);
  EXPECT_FALSE(d.faults.any());
  EXPECT_EQ(d.state, State::kEngaged);
  EXPECT_EQ(d.lateral_source, LateralSource::kNetwork);
  EXPECT_NE(d.caps.binding, CapSource::kSweptPath);
  EXPECT_FALSE(d.stop.inside);
  EXPECT_FALSE(d.forced_accel_mps2.has_value());
  // The operator's wheel is not recovered from: the same arc under steering torque conflicts.
  Supervisor held;
  int h = engage_guarded(held, 8.0);
  SupervisorInput steer = guarded_input(h++, 8.0, 0.0);
  steer.fallback_curvature_1pm = 0.0;
  steer.vehicle.curvature_1pm = 0.03;
  steer.op.steer_torque_nm = 10.0;
  const SupervisorDecision o = held.step(steer);
  EXPECT_EQ(o.path.conflict, PathConflictKind::kCorridorExit);
  EXPECT_FALSE(o.path.recoverable);
}

TEST(SupPathGuardInSupervisor, WithoutAFallbackTheNetworkKeepsTheWheelAndTheGuardBrakes) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  const SupervisorDecision d = sup.step(guarded_input(k++, 8.0, 0.03));  // fallback NaN: no map
  EXPECT_TRUE(d.faults.test(Fault::kSweptPathConflict));
  EXPECT_EQ(d.lateral_source, LateralSource::kNetwork);
  EXPECT_TRUE(d.stop.inside);
}

/// Engaged on a straight lane whose centre is `offset_m` to the car's right (the car sits
/// offset_m left of it) for `ticks` ticks; returns the last decision. Half width 2.5 m: the
/// runtime's corridor of a 4 m lane (lane / 2 + 0.5 m).
SupervisorDecision drive_offset(Supervisor& sup, int& k, double offset_m, int ticks, double half_width_m = 2.5,
                                double speed_mps = 8.0) {
  SupervisorDecision d;
  for (int i = 0; i < ticks; ++i) {
    SupervisorInput in = guarded_input(k++, speed_mps, 0.0);
    in.corridor = straight_corridor(half_width_m, -3.0, 64, -offset_m, in.t_s);
    in.fallback_curvature_1pm = -0.004;
    d = sup.step(in);
  }
  return d;
}

TEST(SupLaneTracking, ASteadyOffsetBeyondTheToleranceIsAFaultAndTheFallbackSteers) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  // 0.6 m left of the centre: the first-order filter (tau 1 s) passes 0.4 m after
  // tau * ln(0.6 / 0.2) = 1.10 s.
  SupervisorDecision d = drive_offset(sup, k, 0.6, 105);
  EXPECT_FALSE(d.faults.test(Fault::kLaneTrackingError));
  EXPECT_NEAR(d.tracking_offset_m, 0.6 * (1.0 - std::exp(-1.05)), 0.01);
  d = drive_offset(sup, k, 0.6, 10);
  EXPECT_TRUE(d.faults.test(Fault::kLaneTrackingError));
  EXPECT_EQ(d.state, State::kSoftDisabling);
  EXPECT_TRUE(d.takeover_request);
  EXPECT_EQ(d.lateral_source, LateralSource::kFallback);
  EXPECT_DOUBLE_EQ(d.target_curvature_1pm, -0.004);
}

TEST(SupLaneTracking, ADriftToTheLaneEdgeIsAFaultAtOnceWhateverTheFilter) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  // Corridor half width 2.5: the footprint's side (offset + 0.9 m) within 0.6 m of its edge
  // means an offset above 1.0 m; 0.95 m is not, 1.05 m is, on the first tick.
  SupervisorDecision d = drive_offset(sup, k, 0.95, 1);
  EXPECT_FALSE(d.faults.test(Fault::kLaneTrackingError));
  d = drive_offset(sup, k, 1.05, 1);
  EXPECT_TRUE(d.faults.test(Fault::kLaneTrackingError));
  EXPECT_LT(std::abs(d.tracking_offset_m), 0.1) << "the filter had no time: the raw bound raised it";
  EXPECT_EQ(d.lateral_source, LateralSource::kFallback);
}

TEST(SupLaneTracking, AnOffsetWithinTheToleranceForAFewSecondsOrAShortExcursionIsNot) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  SupervisorDecision d = drive_offset(sup, k, 0.35, 300);  // 3 s (24 m) at 0.35 m
  EXPECT_FALSE(d.faults.any());
  EXPECT_NEAR(d.tracking_offset_m, 0.35 * (1.0 - std::exp(-3.0)), 0.01);
  EXPECT_NEAR(d.sustained_offset_m, 0.35 * (1.0 - std::exp(-24.0 / 50.0)), 0.01);
  Supervisor sup2;
  k = engage_guarded(sup2, 8.0);
  d = drive_offset(sup2, k, 0.9, 40);  // a short excursion: 0.9 m for 0.4 s ...
  EXPECT_FALSE(d.faults.any());
  d = drive_offset(sup2, k, 0.0, 300);  // ... then centred again
  EXPECT_FALSE(d.faults.any());
  EXPECT_EQ(d.lateral_source, LateralSource::kNetwork);
}

TEST(SupLaneTracking, ASmallOffsetHeldOverDistanceIsAFault) {
  // A slightly biased network, held by its own correction 0.3 m off the centre: under the
  // time filter's 0.4 m for ever, but the average over distance (first order, 50 m) passes
  // 0.2 m after 50 m * ln 3 = 55 m: 687 ticks of 0.08 m.
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  SupervisorDecision d = drive_offset(sup, k, 0.3, 680);
  EXPECT_FALSE(d.faults.any());
  EXPECT_NEAR(d.tracking_offset_m, 0.3, 1e-3);
  EXPECT_NEAR(d.sustained_offset_m, 0.3 * (1.0 - std::pow(50.0 / 50.08, 680)), 1e-4);
  d = drive_offset(sup, k, 0.3, 15);
  EXPECT_TRUE(d.faults.test(Fault::kLaneTrackingError));
  EXPECT_TRUE(d.takeover_request);
  EXPECT_EQ(d.lateral_source, LateralSource::kFallback);
  // The same offset to the other side is the same fault.
  Supervisor right;
  k = engage_guarded(right, 8.0);
  EXPECT_TRUE(drive_offset(right, k, -0.3, 700).faults.test(Fault::kLaneTrackingError));
}

TEST(SupLaneTracking, NeitherAnOffsetUnderTheBoundNorStandingStillNorCurvesToAlternateSidesAccumulate) {
  // 0.15 m for 160 m: the average settles under 0.2 m.
  Supervisor held;
  int k = engage_guarded(held, 8.0);
  SupervisorDecision d = drive_offset(held, k, 0.15, 2000);
  EXPECT_FALSE(d.faults.any());
  EXPECT_NEAR(d.sustained_offset_m, 0.15, 0.01);
  // Standing 0.35 m off the centre for 20 s (a stop at a barrier): no distance, no average.
  Supervisor standing;
  k = engage_guarded(standing, 8.0);
  d = drive_offset(standing, k, 0.35, 2000, 2.5, 0.0);
  EXPECT_FALSE(d.faults.test(Fault::kLaneTrackingError));
  EXPECT_EQ(d.sustained_offset_m, 0.0);
  // The inside line of curves that alternate, 0.3 m to each side for 40 m (500 ticks): the
  // first curve takes the average to 0.3 (1 - q) = 0.17 m, q = (50 / 50.08)^500 = e^-0.8, and
  // from then on it swings within +-0.3 (1 - q) / (1 + q) = +-0.11 m.
  Supervisor curves;
  k = engage_guarded(curves, 8.0);
  const double q = std::pow(50.0 / 50.08, 500);
  double peak = 0.0;
  for (int half = 0; half < 8; ++half) {
    d = drive_offset(curves, k, half % 2 == 0 ? 0.3 : -0.3, 500);
    ASSERT_FALSE(d.faults.any()) << "half period " << half;
    peak = std::max(peak, std::abs(d.sustained_offset_m));
  }
  EXPECT_NEAR(peak, 0.3 * (1.0 - q), 1e-3);
  EXPECT_NEAR(std::abs(d.sustained_offset_m), 0.3 * (1.0 - q) / (1.0 + q), 5e-3);
}

TEST(SupLaneTracking, TheFilterRestartsWhileTheOperatorSteers) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  for (int i = 0; i < 500; ++i) {  // 5 s at 1 m while the driver holds the wheel
    SupervisorInput in = guarded_input(k++, 8.0, 0.0);
    in.corridor = straight_corridor(2.0, -3.0, 64, -1.0, in.t_s);
    in.op.steer_torque_nm = 3.0;
    const SupervisorDecision d = sup.step(in);
    ASSERT_FALSE(d.faults.test(Fault::kLaneTrackingError));
    ASSERT_EQ(d.tracking_offset_m, 0.0);
    ASSERT_EQ(d.sustained_offset_m, 0.0);
  }
}

}  // namespace
}  // namespace sp::sup
