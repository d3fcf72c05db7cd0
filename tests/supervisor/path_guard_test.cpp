// Swept-path and corridor guard: geometry with hand-built lanes and cones, the input watchdog,
// and its wiring in the Supervisor (cap, emergency brake, takeover request, event).
#include "supervisor/path_guard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/harness.h"
#include "supervisor/supervisor.h"

namespace sp::sup {
namespace {

using test::healthy_input;

const PathGuardLimits kLimits{};  // 4.3 x 1.8 m footprint centred on the reference point

/// Straight lane along +x, from x = x0 in 1 m steps (64 points: x0 .. x0 + 63).
LaneCorridor straight_corridor(double half_width_m, double x0_m = -3.0, int count = 64,
                               double y_m = 0.0, double t_s = 0.0) {
  LaneCorridor c;
  c.valid = true;
  c.stamp_s = t_s;
  c.half_width_m = half_width_m;
  c.count = count;
  for (int i = 0; i < count; ++i) c.centreline[static_cast<std::size_t>(i)] = {x0_m + i, y_m};
  return c;
}

/// Lane turning left on a circle of radius r tangent to +x at the origin, from s = -3 m to
/// s = 24.9 m (half a turn of the track's 8 m hairpin), 0.9 m apart.
LaneCorridor arc_corridor(double radius_m, double half_width_m) {
  LaneCorridor c;
  c.valid = true;
  c.half_width_m = half_width_m;
  c.count = 32;
  for (int i = 0; i < c.count; ++i) {
    const double th = (-3.0 + 0.9 * i) / radius_m;
    c.centreline[static_cast<std::size_t>(i)] = {radius_m * std::sin(th), radius_m * (1.0 - std::cos(th))};
  }
  return c;
}

/// Lane straight along +x up to x = turn_at_m, then turning left on a circle of radius r, from
/// s = -3 m in 0.9 m steps (64 points).
LaneCorridor straight_then_arc(double turn_at_m, double radius_m, double half_width_m) {
  LaneCorridor c;
  c.valid = true;
  c.half_width_m = half_width_m;
  c.count = 64;
  for (int i = 0; i < c.count; ++i) {
    const double s = -3.0 + 0.9 * i;
    const double th = std::max(s - turn_at_m, 0.0) / radius_m;
    c.centreline[static_cast<std::size_t>(i)] =
        s <= turn_at_m ? Point2{s, 0.0}
                       : Point2{turn_at_m + radius_m * std::sin(th), radius_m * (1.0 - std::cos(th))};
  }
  return c;
}

Point2 on_arc(double k, double s) { return {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k}; }

PerceivedObstacles cones(std::initializer_list<ObstacleReport> items, double t_s = 0.0) {
  PerceivedObstacles o;
  o.valid = true;
  o.stamp_s = t_s;
  for (const ObstacleReport& r : items) o.items[static_cast<std::size_t>(o.count++)] = r;
  return o;
}

// --- geometry -------------------------------------------------------------------------------

TEST(SupPathGuard, StraightLaneWithDriftingCurvatureLeavesTheCorridorAtThePredictedArcLength) {
  const LaneCorridor lane = straight_corridor(2.0);
  const double k = 0.02;  // a slow drift to the left
  // Independent reference: the front-left corner's lateral offset along the arc, finely.
  double s_exit = 0.0;
  for (double s = 0.0; s < 40.0; s += 1e-3) {
    const double th = k * s;
    const Point2 p = on_arc(k, s);
    const double y_front_left = p.y_m + std::sin(th) * 2.15 + std::cos(th) * 0.9;
    if (y_front_left > 2.0) {
      s_exit = s;
      break;
    }
  }
  ASSERT_NEAR(s_exit, 8.6, 0.1) << "about k s^2/2 + k s L/2 + W/2 = 2.0";
  const SweptPath p = predict_swept_path(k, 30.0, nullptr, &lane, kLimits);
  EXPECT_EQ(p.conflict, PathConflictKind::kCorridorExit);
  EXPECT_GE(p.conflict_s_m, s_exit);
  EXPECT_LT(p.conflict_s_m, s_exit + kLimits.sample_step_m);
  EXPECT_TRUE(p.corridor_checked);
  EXPECT_FALSE(p.obstacles_checked);

  // The same drift to the right leaves on the right at the same arc length.
  const SweptPath right = predict_swept_path(-k, 30.0, nullptr, &lane, kLimits);
  EXPECT_EQ(right.conflict, PathConflictKind::kCorridorExit);
  EXPECT_DOUBLE_EQ(right.conflict_s_m, p.conflict_s_m);

  // Beyond the horizon: nothing reported; straight ahead: nothing either.
  EXPECT_EQ(predict_swept_path(k, 8.0, nullptr, &lane, kLimits).conflict, PathConflictKind::kNone);
  EXPECT_EQ(predict_swept_path(0.0, 50.0, nullptr, &lane, kLimits).conflict, PathConflictKind::kNone);
}

TEST(SupPathGuard, CarAlreadyOutsideTheCorridorConflictsNow) {
  const LaneCorridor lane = straight_corridor(2.0, -3.0, 64, /*y_m=*/1.5);  // car 1.5 m right of centre
  const SweptPath p = predict_swept_path(0.0, 20.0, nullptr, &lane, kLimits);
  EXPECT_EQ(p.conflict, PathConflictKind::kCorridorExit);
  EXPECT_EQ(p.conflict_s_m, 0.0);
}

TEST(SupPathGuard, FollowingAHairpinStaysInsideGoingStraightLeavesIt) {
  const LaneCorridor hairpin = arc_corridor(8.0, 2.0);  // the track's 16 m hairpin
  const SweptPath follow = predict_swept_path(1.0 / 8.0, 40.0, nullptr, &hairpin, kLimits);
  EXPECT_EQ(follow.conflict, PathConflictKind::kNone) << "corner offset ~1.2 m < 2.0 m";
  const SweptPath straight = predict_swept_path(0.0, 40.0, nullptr, &hairpin, kLimits);
  EXPECT_EQ(straight.conflict, PathConflictKind::kCorridorExit);
  EXPECT_GT(straight.conflict_s_m, 2.0);
  EXPECT_LT(straight.conflict_s_m, 3.5) << "the front-right corner is 2 m off at s ~ 2.8 m";
  // Turning the wrong way leaves it on the right, sooner.
  const SweptPath wrong_way = predict_swept_path(-1.0 / 8.0, 40.0, nullptr, &hairpin, kLimits);
  EXPECT_EQ(wrong_way.conflict, PathConflictKind::kCorridorExit);
  EXPECT_LT(wrong_way.conflict_s_m, straight.conflict_s_m);
  EXPECT_NEAR(follow.corridor_end_m, 24.9 - 2.15, 0.5) << "the half turn ends within the horizon";
}

TEST(SupPathGuard, ALateButRightTurnInIsRecoverableOneAtTheCurveIsNot) {
  // A lane follower that turns in at the curve, not before it: at 6 m/s, 2 m before the 8 m
  // hairpin, its straight command leaves the runtime's corridor (4 m lane + 0.5 m margin)
  // within the 6 m it is assumed to persist, but holding it 0.2 s (1.2 m) and then steering as
  // the map follower does (lookahead 9 m, at the limiter's rate) still follows the curve on the
  // lane.
  const PathGuardLimits l{};
  const RecoveryModel recovery{6.0, 5.0 / 36.0, l.recovery_hold_s, l.recovery_rate_1pmps, 9.0,
                               l.recovery_edge_margin_m};
  const double horizon_m = 6.0;
  const LaneCorridor ahead = straight_then_arc(2.0, 8.0, 2.5);
  const SweptPath late_follower = predict_swept_path(0.0, horizon_m, nullptr, &ahead, l, &recovery);
  EXPECT_EQ(late_follower.conflict, PathConflictKind::kCorridorExit) << "the command's own arc leaves";
  EXPECT_TRUE(late_follower.recoverable);
  EXPECT_GT(late_follower.recovery_curvature_1pm, 0.1) << "recovered by turning into the curve";
  // Without a recovery model (no fallback) the same command is a plain conflict.
  const SweptPath no_fallback = predict_swept_path(0.0, horizon_m, nullptr, &ahead, l);
  EXPECT_EQ(no_fallback.conflict, PathConflictKind::kCorridorExit);
  EXPECT_DOUBLE_EQ(no_fallback.conflict_s_m, late_follower.conflict_s_m);
  EXPECT_FALSE(no_fallback.recoverable);
  // The curve begins under the car: going straight, the footprint leaves the lane before the
  // recovery can turn it.
  const LaneCorridor now = straight_then_arc(0.0, 8.0, 2.5);
  const SweptPath too_late = predict_swept_path(0.0, horizon_m, nullptr, &now, l, &recovery);
  EXPECT_EQ(too_late.conflict, PathConflictKind::kCorridorExit);
  EXPECT_FALSE(too_late.recoverable);
  // Turning the wrong way 2 m before the curve, or a recovery a tenth as fast as the limiter.
  EXPECT_FALSE(predict_swept_path(-0.1, horizon_m, nullptr, &ahead, l, &recovery).recoverable);
  RecoveryModel sluggish = recovery;
  sluggish.rate_1pmps = 0.1 * l.recovery_rate_1pmps;
  EXPECT_FALSE(predict_swept_path(0.0, horizon_m, nullptr, &ahead, l, &sluggish).recoverable);
  // A recovery that may use the corridor's margin (edge margin 0) reaches farther.
  RecoveryModel wide = recovery;
  wide.edge_margin_m = 0.0;
  const LaneCorridor closer = straight_then_arc(1.0, 8.0, 2.5);
  EXPECT_FALSE(predict_swept_path(0.0, horizon_m, nullptr, &closer, l, &recovery).recoverable);
  EXPECT_TRUE(predict_swept_path(0.0, horizon_m, nullptr, &closer, l, &wide).recoverable);
}

TEST(SupPathGuard, AConflictWithinTheHoldIsNeverRecoverable) {
  const PathGuardLimits l{};
  const LaneCorridor lane = straight_corridor(2.0, -3.0, 64, /*y_m=*/1.5);  // the car is off the lane now
  const RecoveryModel recovery{8.0, 0.078, l.recovery_hold_s, l.recovery_rate_1pmps, 12.0,
                               l.recovery_edge_margin_m};
  const SweptPath p = predict_swept_path(0.0, 20.0, nullptr, &lane, l, &recovery);
  EXPECT_EQ(p.conflict_s_m, 0.0);
  EXPECT_FALSE(p.recoverable);
  // A cone 1 m ahead, inside the 1.6 m hold: touched before any recovery begins.
  const PerceivedObstacles cone = cones({{3.2, 0.0, 0.15}});
  const LaneCorridor centred = straight_corridor(2.0);
  const SweptPath c = predict_swept_path(0.0, 20.0, &cone, &centred, l, &recovery);
  EXPECT_EQ(c.conflict, PathConflictKind::kObstacle);
  EXPECT_FALSE(c.recoverable);
  // A cone 10 m ahead on the lane's centre: the fallback follows the centre into it too, so
  // it is no recovery; one beside the lane is no conflict at all.
  const PerceivedObstacles far_cone = cones({{12.0, 0.0, 0.15}});
  const SweptPath f = predict_swept_path(0.0, 20.0, &far_cone, &centred, l, &recovery);
  EXPECT_EQ(f.conflict, PathConflictKind::kObstacle);
  EXPECT_FALSE(f.recoverable);
  // Drifting left toward a cone at the lane's left edge: the fallback's way back to the centre
  // passes it.
  const PerceivedObstacles edge_cone = cones({{10.0, 1.8, 0.15}});
  const SweptPath e = predict_swept_path(0.02, 20.0, &edge_cone, &centred, l, &recovery);
  EXPECT_EQ(e.conflict, PathConflictKind::kObstacle);
  EXPECT_TRUE(e.recoverable);
}

TEST(SupPathGuard, ConeOnTheArcIsTouchedConeBesideItIsNot) {
  const double k = 0.05;
  const Point2 c = on_arc(k, 12.0);
  const PerceivedObstacles on_path = cones({{c.x_m, c.y_m, 0.2}});
  const SweptPath hit = predict_swept_path(k, 30.0, &on_path, nullptr, kLimits);
  EXPECT_EQ(hit.conflict, PathConflictKind::kObstacle);
  EXPECT_EQ(hit.obstacle_index, 0);
  // The front bumper (2.15 m ahead) reaches radius + clearance (0.4 m) before the cone.
  EXPECT_NEAR(hit.conflict_s_m, 12.0 - 2.15 - 0.4, 0.3);

  // Beside the arc: 1.6 m from the arc's centre line, outside 0.9 m + 0.2 m + 0.2 m clearance.
  const double th = k * 12.0;
  const Point2 beside{c.x_m + std::sin(th) * 1.6, c.y_m - std::cos(th) * 1.6};
  const PerceivedObstacles clear = cones({{beside.x_m, beside.y_m, 0.2}});
  EXPECT_EQ(predict_swept_path(k, 30.0, &clear, nullptr, kLimits).conflict, PathConflictKind::kNone);
  // Not vacuous: 1.2 m beside it is inside the clearance band and is touched.
  const Point2 close{c.x_m + std::sin(th) * 1.2, c.y_m - std::cos(th) * 1.2};
  const PerceivedObstacles grazing = cones({{beside.x_m, beside.y_m, 0.2}, {close.x_m, close.y_m, 0.2}});
  const SweptPath graze = predict_swept_path(k, 30.0, &grazing, nullptr, kLimits);
  EXPECT_EQ(graze.conflict, PathConflictKind::kObstacle);
  EXPECT_EQ(graze.obstacle_index, 1);
  // A cone on the straight line ahead, but the car turns away from it: not on the arc.
  const PerceivedObstacles ahead = cones({{20.0, 0.0, 0.2}});
  EXPECT_EQ(predict_swept_path(0.15, 30.0, &ahead, nullptr, kLimits).conflict, PathConflictKind::kNone);
  EXPECT_EQ(predict_swept_path(0.0, 30.0, &ahead, nullptr, kLimits).conflict, PathConflictKind::kObstacle);
}

TEST(SupPathGuard, TheKnownCorridorEndingBeforeTheHorizonIsReportedNotAConflict) {
  const LaneCorridor short_lane = straight_corridor(2.0, -3.0, 14);  // to x = 10 m
  const SweptPath p = predict_swept_path(0.0, 30.0, nullptr, &short_lane, kLimits);
  EXPECT_EQ(p.conflict, PathConflictKind::kNone);
  EXPECT_NEAR(p.corridor_end_m, 10.0 - 2.15, kLimits.sample_step_m) << "the front corners pass the end";
  // Obstacles are still checked beyond the corridor's end.
  const PerceivedObstacles far = cones({{20.0, 0.0, 0.2}});
  EXPECT_EQ(predict_swept_path(0.0, 30.0, &far, &short_lane, kLimits).conflict, PathConflictKind::kObstacle);
}

TEST(SupPathGuard, NonFiniteCurvatureOrHorizonChecksTheCarAsItStands) {
  const LaneCorridor lane = straight_corridor(2.0);
  const SweptPath p = predict_swept_path(std::nan(""), 30.0, nullptr, &lane, kLimits);
  EXPECT_EQ(p.conflict, PathConflictKind::kNone);
  EXPECT_EQ(p.horizon_m, 0.0);
  EXPECT_EQ(predict_swept_path(0.0, std::numeric_limits<double>::infinity(), nullptr, &lane, kLimits).horizon_m, 0.0);
  EXPECT_EQ(predict_swept_path(0.0, 500.0, nullptr, &lane, kLimits).horizon_m, kLimits.max_horizon_m);
  const SweptPath none = predict_swept_path(0.1, 30.0, nullptr, nullptr, kLimits);
  EXPECT_FALSE(none.obstacles_checked || none.corridor_checked);
  EXPECT_EQ(none.conflict, PathConflictKind::kNone);
  EXPECT_STREQ(path_conflict_name(PathConflictKind::kCorridorExit), "corridor_exit");
  EXPECT_STREQ(path_conflict_name(PathConflictKind::kObstacle), "obstacle");
  EXPECT_STREQ(path_conflict_name(PathConflictKind::kNone), "none");
}

// --- input watchdog --------------------------------------------------------------------------

TEST(SupPathGuardInputs, UnavailableUnlessRequiredStaleFutureAndMalformedAreFaults) {
  const PerceivedObstacles no_obstacles;
  const LaneCorridor no_corridor;
  PathInputCheck r = check_path_inputs(1.0, no_obstacles, false, no_corridor, false, kLimits);
  EXPECT_FALSE(r.obstacles_usable || r.corridor_usable);
  EXPECT_FALSE(r.faults.any()) << "never reported, not required: guard unavailable";
  r = check_path_inputs(1.0, no_obstacles, true, no_corridor, true, kLimits);
  EXPECT_TRUE(r.faults.test(Fault::kObstaclesInputInvalid));
  EXPECT_TRUE(r.faults.test(Fault::kCorridorInputInvalid));

  const PerceivedObstacles fresh = cones({{5.0, 0.0, 0.2}}, 0.9);
  const LaneCorridor lane = straight_corridor(2.0, -3.0, 64, 0.0, 0.9);
  r = check_path_inputs(1.0, fresh, false, lane, false, kLimits);
  EXPECT_TRUE(r.obstacles_usable && r.corridor_usable);
  EXPECT_FALSE(r.faults.any());
  EXPECT_FALSE(check_path_inputs(1.0, cones({}, 1.0), false, lane, false, kLimits).faults.any())
      << "a valid empty report is 'nothing seen'";

  struct Case {
    const char* what;
    PerceivedObstacles o;
    LaneCorridor c;
    Fault expected;
  };
  std::vector<Case> cases;
  auto add = [&](const char* what, auto mutate_o, auto mutate_c, Fault f) {
    Case cs{what, fresh, lane, f};
    mutate_o(cs.o);
    mutate_c(cs.c);
    cases.push_back(cs);
  };
  auto keep_o = [](PerceivedObstacles&) {};
  auto keep_c = [](LaneCorridor&) {};
  add("obstacles stale", [](PerceivedObstacles& o) { o.stamp_s = 0.7; }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacles future", [](PerceivedObstacles& o) { o.stamp_s = 1.01; }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacles NaN stamp", [](PerceivedObstacles& o) { o.stamp_s = std::nan(""); }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacles count 33", [](PerceivedObstacles& o) { o.count = 33; }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacles count -1", [](PerceivedObstacles& o) { o.count = -1; }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacle NaN x", [](PerceivedObstacles& o) { o.items[0].x_m = std::nan(""); }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacle negative radius", [](PerceivedObstacles& o) { o.items[0].radius_m = -0.1; }, keep_c, Fault::kObstaclesInputInvalid);
  add("obstacle huge radius", [](PerceivedObstacles& o) { o.items[0].radius_m = 50.0; }, keep_c, Fault::kObstaclesInputInvalid);
  add("corridor stale", keep_o, [](LaneCorridor& c) { c.stamp_s = 0.5; }, Fault::kCorridorInputInvalid);
  add("corridor future", keep_o, [](LaneCorridor& c) { c.stamp_s = 2.0; }, Fault::kCorridorInputInvalid);
  add("corridor count 1", keep_o, [](LaneCorridor& c) { c.count = 1; }, Fault::kCorridorInputInvalid);
  add("corridor count 65", keep_o, [](LaneCorridor& c) { c.count = 65; }, Fault::kCorridorInputInvalid);
  add("corridor half width 0", keep_o, [](LaneCorridor& c) { c.half_width_m = 0.0; }, Fault::kCorridorInputInvalid);
  add("corridor half width NaN", keep_o, [](LaneCorridor& c) { c.half_width_m = std::nan(""); }, Fault::kCorridorInputInvalid);
  add("corridor NaN point", keep_o, [](LaneCorridor& c) { c.centreline[10].y_m = std::nan(""); }, Fault::kCorridorInputInvalid);
  add("corridor 2 m gap", keep_o, [](LaneCorridor& c) { c.centreline[10].x_m += 1.5; }, Fault::kCorridorInputInvalid);
  add("corridor repeated point", keep_o, [](LaneCorridor& c) { c.centreline[11] = c.centreline[10]; }, Fault::kCorridorInputInvalid);
  for (const Case& cs : cases) {
    const PathInputCheck got = check_path_inputs(1.0, cs.o, false, cs.c, false, kLimits);
    EXPECT_TRUE(got.faults.test(cs.expected)) << cs.what;
    EXPECT_EQ(got.faults.bits(), FaultSet{}.bits() | (1u << static_cast<unsigned>(cs.expected))) << cs.what;
    EXPECT_EQ(got.obstacles_usable, cs.expected != Fault::kObstaclesInputInvalid) << cs.what;
    EXPECT_EQ(got.corridor_usable, cs.expected != Fault::kCorridorInputInvalid) << cs.what;
  }
}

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

TEST(SupPathGuard, CorridorOffsetIsSignedLeftPositive) {
  EXPECT_NEAR(corridor_offset_m(straight_corridor(2.0, -3.0, 64, /*y_m=*/-0.7)), 0.7, 1e-12);
  EXPECT_NEAR(corridor_offset_m(straight_corridor(2.0, -3.0, 64, /*y_m=*/0.4)), -0.4, 1e-12);
  // On the hairpin's arc the car at the origin is on the circle, inside the polyline's 0.9 m
  // chord by at most its sagitta r (1 - cos(0.9 / 2r)) = 12.7 mm: to the right of it.
  const double sagitta = 8.0 * (1.0 - std::cos(0.9 / 16.0));
  EXPECT_LT(corridor_offset_m(arc_corridor(8.0, 2.0)), 0.0);
  EXPECT_GT(corridor_offset_m(arc_corridor(8.0, 2.0)), -sagitta);
  LaneCorridor one = straight_corridor(2.0, -3.0, 1);
  EXPECT_TRUE(std::isnan(corridor_offset_m(one)));
}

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
SupervisorDecision drive_offset(Supervisor& sup, int& k, double offset_m, int ticks, double half_width_m = 2.5) {
  SupervisorDecision d;
  for (int i = 0; i < ticks; ++i) {
    SupervisorInput in = guarded_input(k++, 8.0, 0.0);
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

TEST(SupLaneTracking, AnOffsetWithinTheToleranceOrAShortExcursionIsNot) {
  Supervisor sup;
  int k = engage_guarded(sup, 8.0);
  SupervisorDecision d = drive_offset(sup, k, 0.35, 1000);  // 10 s at 0.35 m
  EXPECT_FALSE(d.faults.any());
  EXPECT_NEAR(d.tracking_offset_m, 0.35, 1e-3);
  Supervisor sup2;
  k = engage_guarded(sup2, 8.0);
  d = drive_offset(sup2, k, 0.9, 40);  // a short excursion: 0.9 m for 0.4 s ...
  EXPECT_FALSE(d.faults.any());
  d = drive_offset(sup2, k, 0.0, 300);  // ... then centred again
  EXPECT_FALSE(d.faults.any());
  EXPECT_EQ(d.lateral_source, LateralSource::kNetwork);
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
  }
}

}  // namespace
}  // namespace sp::sup
