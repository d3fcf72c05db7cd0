#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "support/test_tracks.h"
#include "track_sim/track.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

TEST(TrackGeometry, DefaultTrackReplicatesThePaperFigure) {
  const Track t = Track::load(test::kDefaultTrack);
  // Two 90 m straights and two 16 m-diameter hairpins: 180 + 2 * pi * 8.
  EXPECT_NEAR(t.length_m(), 180.0 + 2 * kPi * 8.0, 0.05);
  EXPECT_GE(t.length_m(), 200.0);
  EXPECT_LE(t.length_m(), 250.0);
  EXPECT_LE(t.spec().speed_limit_kph, 40.0);
  // Mid-hairpin curvature is 1/8 m (left turns positive), straights are straight.
  EXPECT_NEAR(t.centreline().curvature_at(90.0 + kPi * 4.0), 1.0 / 8.0, 1e-3);
  EXPECT_NEAR(t.centreline().curvature_at(205.13 + kPi * 4.0), 1.0 / 8.0, 1e-3);
  EXPECT_NEAR(t.centreline().curvature_at(10.0), 0.0, 1e-6);
  EXPECT_NEAR(t.centreline().curvature_at(160.0), 0.0, 1e-6);
  // The hairpins are 16 m across: the two straights are 16 m apart.
  EXPECT_NEAR((t.centreline().point_at(45.0) - t.centreline().point_at(115.13 + 45.0)).norm(), 16.0, 0.05);
  // Everything the figure shows is there.
  EXPECT_EQ(t.spec().barriers.size(), 1u);
  EXPECT_EQ(t.spec().chicanes.size(), 1u);
  EXPECT_GT(t.cones().size(), 10u);
  EXPECT_GT(t.jersey_blocks().size(), 5u);
  bool parking = false;
  for (const auto& a : t.areas()) parking = parking || a.kind == AreaSpec::Kind::Parking;
  EXPECT_TRUE(parking);
}

TEST(TrackGeometry, ChicaneShiftsTheLaneAndWidensTheAsphalt) {
  const Track t = Track::load(test::kDefaultTrack);
  const ChicaneSpec& c = t.spec().chicanes.front();
  EXPECT_DOUBLE_EQ(t.lane_offset_m(c.s_m - 1.0), 0.0);
  EXPECT_NEAR(t.lane_offset_m(c.s_m + c.length_m / 2), c.shift_m, 1e-9);
  const RoadBounds b = t.road_bounds(c.s_m + c.length_m / 2);
  EXPECT_NEAR(b.right_m, c.shift_m - 2.0, 1e-9);
  EXPECT_NEAR(b.left_m, 2.0, 1e-9);
  // Every cone stands on asphalt, outside the driven lane.
  for (const auto& p : t.cones()) {
    const PathProjection pr = t.centreline().project(p);
    EXPECT_TRUE(t.on_road(p, pr.s_m));
    EXPECT_GT(std::abs(pr.lateral_m - t.lane_offset_m(pr.s_m)), 2.0);
  }
}

TEST(TrackGeometry, CheckpointsAreOrderedAndEndAtTheFinishLine) {
  const Track t = Track::load(test::kDefaultTrack);
  const auto cps = t.checkpoint_s();
  ASSERT_EQ(cps.size(), 8u);
  for (std::size_t i = 1; i < cps.size(); ++i) EXPECT_GT(cps[i], cps[i - 1]);
  EXPECT_DOUBLE_EQ(cps.back(), t.length_m());
}

TEST(TrackGeometry, OnRoadMatchesTheLaneWidth) {
  const Track t(parse_track_spec(test::oval_yaml(), "oval"));
  EXPECT_TRUE(t.on_road(t.point_at(30.0, 1.9), 30.0));
  EXPECT_FALSE(t.on_road(t.point_at(30.0, 2.1), 30.0));
  EXPECT_FALSE(t.on_road(t.point_at(30.0, -2.1), 30.0));
}

TEST(TrackGeometry, SpeedZonesLowerTheLimit) {
  const Track t(parse_track_spec(test::oval_yaml() + "zones:\n  - {from_m: 10, to_m: 20, limit_kph: 20}\n", "oval"));
  EXPECT_NEAR(t.speed_limit_mps(15.0), kph_to_mps(20.0), 1e-9);
  EXPECT_NEAR(t.speed_limit_mps(25.0), kph_to_mps(40.0), 1e-9);
}

}  // namespace
}  // namespace sp::sim
