// Swept-path and corridor guard: geometry with hand-built lanes and cones (the constant arc, the
// fallback's recovery, the corridor offset) and the input watchdog. Its wiring in the Supervisor:
// path_guard_supervisor_test.cpp.
#include "supervisor/path_guard.h"

#include <gtest/gtest.h>

#include <cmath>

#include "corridor_fixtures.h"

namespace sp::sup {
namespace {

using test::arc_corridor;
using test::cones;
using test::on_arc;
using test::straight_corridor;
using test::straight_then_arc;

const PathGuardLimits kLimits{};  // 4.3 x 1.8 m footprint centred on the reference point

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

TEST(SupPathGuard, TheRecoveryModelSteersWithinTheLimitersBoundAndTheFollowersLookahead) {
  const PathGuardLimits l{};
  // 5.6 m/s (held-out gen_9010): the limiter lets through 3 / 5.6^2 = 0.096 1/m, tighter than the
  // supervisor's 5 m/s^2 clamp (0.159 1/m).
  const RecoveryModel m = recovery_model(l, 5.6, 5.0 / (5.6 * 5.6));
  EXPECT_NEAR(m.max_curvature_1pm, 3.0 / (5.6 * 5.6), 1e-12);
  EXPECT_NEAR(m.lookahead_m, 1.5 * 5.6, 1e-12);
  EXPECT_DOUBLE_EQ(m.hold_s, l.recovery_hold_s);
  EXPECT_DOUBLE_EQ(m.edge_margin_m, l.recovery_edge_margin_m);
  // Slow: the geometric bound and the follower's minimum lookahead; a tighter command clamp wins.
  const RecoveryModel slow = recovery_model(l, 1.0, 0.3);
  EXPECT_DOUBLE_EQ(slow.max_curvature_1pm, l.recovery_max_curvature_1pm);
  EXPECT_DOUBLE_EQ(slow.lookahead_m, l.recovery_lookahead_min_m);
  EXPECT_DOUBLE_EQ(recovery_model(l, 1.0, 0.1).max_curvature_1pm, 0.1);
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

}  // namespace
}  // namespace sp::sup
