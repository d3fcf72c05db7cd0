// A scripted swerve into the chicane's cones yields a collision event naming a cone, and the
// lap in which it happened is failed even though the expert completes it afterwards. The range
// sensor (World::obstacle_ahead) sees a warning triangle wherever it stands across the car's path.
#include <gtest/gtest.h>

#include "support/test_tracks.h"
#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

namespace sp::sim {
namespace {

TEST(Collision, DrivingStraightIntoTheConesFailsTheLap) {
  const Track track = Track::load(test::kDefaultTrack);
  SimConfig cfg;
  cfg.randomize_start = false;
  SimSession s(track, cfg);
  ExpertDriver expert(track, driver_style("normal"));
  bool hit_cone = false;
  bool recovered = false;
  std::optional<LapRecord> lap;
  for (int i = 0; i < 30000 && !lap; ++i) {
    const GroundTruth g = s.ground_truth();
    // The expert drives, except that in the chicane's entry taper the wheel is yanked left,
    // toward the cone line, until the first contact.
    ActuatorCommand cmd = expert.drive(g, cfg.physics_dt_s);
    if (!hit_cone && g.ego_s_m > 27.0 && g.ego_s_m < 45.0) cmd.curvature_1pm = 0.15;
    StepResult r = s.step(cmd);
    for (const Contact& c : r.contacts) hit_cone = hit_cone || c.kind == ObjectKind::Cone;
    recovered = recovered || r.recovered;
    lap = r.lap_finished;
  }
  ASSERT_TRUE(hit_cone);
  EXPECT_TRUE(recovered);  // pinned against the static cone, then towed back onto the lane
  ASSERT_TRUE(lap.has_value());
  EXPECT_TRUE(lap->completed);
  EXPECT_FALSE(lap->valid());
  ASSERT_GE(lap->count(LapEvent::Kind::Collision), 1);
  EXPECT_EQ(lap->events.front().kind, LapEvent::Kind::Collision);
  EXPECT_EQ(lap->events.front().detail.rfind("cone#", 0), 0u) << lap->events.front().detail;
}

/// The replica with its warning triangle placed, the car 12 m before it (past the chicane).
class ObstacleAhead : public ::testing::Test {
 protected:
  static SimConfig fixed_start() {
    SimConfig cfg;
    cfg.randomize_start = false;
    return cfg;
  }
  void SetUp() override { world().place_triangle(0); }
  World& world() { return session_.world(); }
  /// Puts the car `lateral_m` beside the triangle's lane position, 12 m before it.
  void car_at(double lateral_m) { world().reset_ego(triangle_s_m_ - 12.0, lateral_m, 0.0); }
  /// Front bumper 2.15 m ahead of the centre; the triangle's near edge ~0.2 m before its centre.
  static constexpr double kExpected_m = 12.0 - 2.15 - 0.2;

 private:
  const Track track_ = Track::load(test::kDefaultTrack);
  SimSession session_{track_, fixed_start()};
  const double triangle_s_m_ = track_.spec().triangles.front().s_m;
};

TEST_F(ObstacleAhead, SeesTheTriangleByRayCastAndNotOnceItIsRemoved) {
  car_at(0.0);
  const auto hit = world().obstacle_ahead(60.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->kind, ObjectKind::Triangle);
  EXPECT_NEAR(hit->distance_m, kExpected_m, 0.5);
  world().remove_triangle(0);
  EXPECT_FALSE(world().obstacle_ahead(60.0).has_value());
}

TEST_F(ObstacleAhead, SeesATriangleAnywhereAcrossTheCarsWidth) {
  // The 0.7 m triangle on the lane centre, the car beside it at every lateral offset where its
  // body would hit it: the rays must not let it pass between them. Three rays 0.8 m apart (the
  // sensor before) missed it with the car 0.4 m off (an emergency brake at 3.4 m on a
  // hand-written track, where the triangle had been unseen for 2.5 s).
  for (double lat = -0.8; lat <= 0.8 + 1e-9; lat += 0.05) {
    car_at(lat);
    const auto hit = world().obstacle_ahead(60.0);
    ASSERT_TRUE(hit.has_value()) << "car " << lat << " m off the triangle";
    EXPECT_EQ(hit->kind, ObjectKind::Triangle) << lat;
    EXPECT_NEAR(hit->distance_m, kExpected_m, 0.5) << lat;
  }
  // Far enough beside it that the car's body clears it, it is not in the path.
  car_at(1.6);
  EXPECT_FALSE(world().obstacle_ahead(60.0).has_value());
}

}  // namespace
}  // namespace sp::sim
