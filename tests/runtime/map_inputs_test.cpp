// Map inputs at the localised pose: a straight map with a curve ahead gives the zone cap, the
// binding curve and its distance; the lane follower steers back towards the centre; without a
// map or a valid localisation everything is "unknown".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "runtime/loop_config.h"
#include "runtime/map_inputs.h"
#include "supervisor/path_guard.h"

namespace sp::rt {
namespace {

/// 100 m straight along +x, then a left curve of radius 20 m (on a 300 m lap).
class TestMap final : public MapView {
 public:
  [[nodiscard]] double length_m() const override { return 300.0; }
  [[nodiscard]] double speed_limit_mps(double s) const override { return s < 50.0 ? 8.0 : 11.0; }
  [[nodiscard]] double lane_curvature_1pm(double s) const override { return s >= 100.0 ? 0.05 : 0.0; }
  [[nodiscard]] Pose2 lane_centre(double s) const override { return {s, 0.0, 0.0}; }  // straight enough here
  [[nodiscard]] double lane_half_width_m(double) const override { return 2.0; }
};

Localization at(double s, double lateral, double heading = 0.0) {
  Localization l;
  l.valid = true;
  l.s_m = s;
  l.lateral_m = lateral;
  l.heading_error_rad = heading;
  return l;
}

TEST(MapInputs, ZoneCapAndTheBindingCurveAhead) {
  const TestMap map;
  const MapInputs m = map_inputs(&map, at(80.0, 0.0), 10.0, MapInputsConfig{}, sup::SpeedLimits{});
  EXPECT_EQ(m.zone_speed_cap_mps, 11.0);
  EXPECT_DOUBLE_EQ(m.path_curvature_1pm, 0.05);
  EXPECT_NEAR(m.path_curvature_distance_m, 20.0, 0.5);
}

TEST(MapInputs, TheLaneFollowerSteersBackTowardsTheCentre) {
  const TestMap map;
  EXPECT_LT(follow_lane_curvature_1pm(map, at(10.0, 1.0), 5.0), 0.0);   // left of centre: steer right
  EXPECT_GT(follow_lane_curvature_1pm(map, at(10.0, -1.0), 5.0), 0.0);  // right of centre: steer left
  EXPECT_NEAR(follow_lane_curvature_1pm(map, at(10.0, 0.0), 5.0), 0.0, 1e-12);
  // Pure pursuit: kappa = 2 y / L^2 with the target 1 m to the right at 5 m ahead.
  EXPECT_NEAR(follow_lane_curvature_1pm(map, at(10.0, 1.0), 5.0), 2.0 * -1.0 / 26.0, 1e-9);
}

TEST(MapInputs, WithoutAMapOrAValidLocalisationNothingIsKnown) {
  const TestMap map;
  for (const MapInputs& m : {map_inputs(nullptr, at(10.0, 0.0), 5.0, MapInputsConfig{}, sup::SpeedLimits{}),
                             map_inputs(&map, Localization{}, 5.0, MapInputsConfig{}, sup::SpeedLimits{}),
                             map_inputs(&map, at(std::nan(""), 0.0), 5.0, MapInputsConfig{}, sup::SpeedLimits{})}) {
    EXPECT_TRUE(std::isinf(m.zone_speed_cap_mps));
    EXPECT_EQ(m.path_curvature_1pm, 0.0);
    EXPECT_TRUE(std::isnan(m.map_follow_curvature_1pm));
  }
}

/// A straight map whose lane shifts `shift_m` to the left over a quintic taper of `ramp_m`
/// from s = 20 m (a chicane's road deviation, written as steep as a track file may).
class ShiftedLaneMap final : public MapView {
 public:
  ShiftedLaneMap(double shift_m, double ramp_m) : shift_m_(shift_m), ramp_m_(ramp_m) {}
  [[nodiscard]] double length_m() const override { return 300.0; }
  [[nodiscard]] double speed_limit_mps(double) const override { return 8.0; }
  [[nodiscard]] double lane_curvature_1pm(double) const override { return 0.0; }
  [[nodiscard]] Pose2 lane_centre(double s) const override {
    const double u = std::clamp((s - 20.0) / ramp_m_, 0.0, 1.0);
    const double y = shift_m_ * u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    const double dy = shift_m_ * 30.0 * u * u * (1.0 - u) * (1.0 - u) / ramp_m_;
    return {s, y, std::atan(dy)};
  }
  [[nodiscard]] double lane_half_width_m(double) const override { return 2.0; }

 private:
  double shift_m_, ramp_m_;
};

TEST(MapInputs, TheCorridorStepsAlongTheDrivenLaneSoASteepTaperStaysWellFormed) {
  // 4.5 m over 8 m: the lane runs at up to 46 degrees to the map's s, 1.45x longer. Points
  // at equal steps of s were 1.09 m apart there, past the guard's 1.05 m, and the corridor
  // was refused as malformed (a takeover request every lap of such a track).
  const ShiftedLaneMap map(4.5, 8.0);
  const MapInputsConfig cfg;
  for (double s = 0.0; s <= 40.0; s += 0.5) {
    const sup::LaneCorridor c = lane_corridor(map, at(s, 0.0), cfg.corridor_margin_m, cfg.corridor_behind_m,
                                              cfg.corridor_step_m);
    for (int i = 1; i < c.count; ++i) {
      const sup::Point2& p = c.centreline[static_cast<std::size_t>(i)];
      const sup::Point2& q = c.centreline[static_cast<std::size_t>(i - 1)];
      ASSERT_NEAR(std::hypot(p.x_m - q.x_m, p.y_m - q.y_m), cfg.corridor_step_m, 0.01 * cfg.corridor_step_m)
          << "s " << s << " point " << i;
    }
    const sup::PathInputCheck check =
        sup::check_path_inputs(c.stamp_s, sup::PerceivedObstacles{}, false, c, true, sup::PathGuardLimits{});
    EXPECT_TRUE(check.corridor_usable) << "s " << s;
  }
  // On a straight lane the steps are exact and the corridor starts the configured way behind.
  const sup::LaneCorridor straight = lane_corridor(TestMap{}, at(50.0, 0.0), 0.5, 2.0, 0.75);
  EXPECT_NEAR(straight.centreline[0].x_m, -2.0, 1e-9);
  EXPECT_NEAR(straight.centreline[63].x_m, -2.0 + 63 * 0.75, 1e-9);
}

// The swept-path guard models the fallback's recovery with the map follower's lookahead and the
// curvature limiter's bounds: a config where they differ is refused, naming both.
TEST(LoopConfigRecoveryModel, MustMatchTheFollowerAndTheLimiter) {
  LoopConfig ok;
  ok.tree_file = "t.xml";
  ok.speed_controller_file = "s.yaml";
  EXPECT_EQ(ok.validate(), "");
  auto refused = [&](auto&& change, const std::string& names) {
    LoopConfig c = ok;
    change(c);
    const std::string e = c.validate();
    EXPECT_NE(e.find(names), std::string::npos) << e;
  };
  refused([](LoopConfig& c) { c.map.follow_lookahead_s = 2.0; }, "map.follow_lookahead_*");
  refused([](LoopConfig& c) { c.curvature.max_lateral_accel_mps2 = 2.0; }, "curvature limiter's bounds");
  refused([](LoopConfig& c) { c.curvature.max_rate_1pmps = 0.2; }, "curvature.max_rate_1pmps");
  refused([](LoopConfig& c) { c.map.corridor_margin_m = 0.8; }, "map.corridor_margin_m");
}

// The curve cap leaves the curvature limiter room to correct: equal bounds are refused.
TEST(LoopConfigCurveCap, MustStayBelowTheCurvatureLimitersBound) {
  LoopConfig c;
  c.tree_file = "t.xml";
  c.speed_controller_file = "s.yaml";
  EXPECT_LE(kCurveCapHeadroom * c.supervisor.speed.a_lat_max_mps2, c.curvature.max_lateral_accel_mps2);
  c.supervisor.speed.a_lat_max_mps2 = c.curvature.max_lateral_accel_mps2;
  const std::string e = c.validate();
  EXPECT_NE(e.find("supervisor.speed.a_lat_max_mps2"), std::string::npos) << e;
  EXPECT_NE(e.find("pulled back"), std::string::npos) << e;
}

}  // namespace
}  // namespace sp::rt
