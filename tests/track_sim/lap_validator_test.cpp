#include <gtest/gtest.h>

#include "support/test_tracks.h"
#include "track_sim/lap_validator.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

class LapValidatorTest : public ::testing::Test {
 protected:
  Track track{parse_track_spec(test::oval_yaml(), "oval")};
  LapValidator v{track, 100.0};

  // Drives the sample point from s0 forward by `distance` in 0.5 m steps at 5 m/s.
  std::optional<LapRecord> drive(double& t, double& s, double distance, bool on_road = true) {
    std::optional<LapRecord> out;
    for (double d = 0; d < distance; d += 0.5) {
      t += 0.1;
      s = track.centreline().wrap(s + 0.5);
      auto r = v.update({t, s, 5.0, on_road});
      if (r) out = r;
    }
    return out;
  }
};

TEST_F(LapValidatorTest, ALapNeedsEveryCheckpointAndTheLine) {
  double t = 0, s = track.length_m() - 2.0;
  v.start(t, s);
  EXPECT_FALSE(drive(t, s, track.length_m() - 1.0).has_value());
  const auto lap = drive(t, s, 3.0);
  ASSERT_TRUE(lap.has_value());
  EXPECT_TRUE(lap->completed);
  EXPECT_TRUE(lap->valid());
  EXPECT_EQ(lap->index, 1);
  // The lap starts when the line is crossed, not when the run starts.
  EXPECT_NEAR(lap->time_s(), track.length_m() / 5.0, 0.3);
}

TEST_F(LapValidatorTest, DrivingBackwardsNeverCompletesALap) {
  double t = 0, s = 10.0;
  v.start(t, s);
  for (int i = 0; i < 2000; ++i) {
    t += 0.1;
    s = track.centreline().wrap(s - 0.5);
    EXPECT_FALSE(v.update({t, s, 5.0, true}).has_value());
  }
}

TEST_F(LapValidatorTest, OffTrackFailsTheLapOncePerExcursion) {
  double t = 0, s = 0.0;
  v.start(t, s);
  drive(t, s, 20.0);
  drive(t, s, 5.0, /*on_road=*/false);
  const auto lap = drive(t, s, track.length_m());
  ASSERT_TRUE(lap.has_value());
  EXPECT_FALSE(lap->valid());
  EXPECT_EQ(lap->count(LapEvent::Kind::OffTrack), 1);
}

TEST_F(LapValidatorTest, BarrierPassedWhileClosedFailsTheLap) {
  double t = 0, s = 0.0;
  v.start(t, s);
  v.barrier_crossed(t, 0, /*open=*/true);
  v.barrier_crossed(t, 0, /*open=*/false);
  const auto lap = drive(t, s, track.length_m() + 1.0);
  ASSERT_TRUE(lap.has_value());
  EXPECT_EQ(lap->count(LapEvent::Kind::BarrierViolation), 1);
  EXPECT_FALSE(lap->valid());
}

TEST_F(LapValidatorTest, SupervisorEventsAreCountedButDoNotFailTheLap) {
  double t = 0, s = 0.0;
  v.start(t, s);
  v.add_event(t, LapEvent::Kind::Intervention, "speed cap");
  const auto lap = drive(t, s, track.length_m() + 1.0);
  ASSERT_TRUE(lap.has_value());
  EXPECT_TRUE(lap->valid());
  EXPECT_EQ(lap->count(LapEvent::Kind::Intervention), 1);
}

TEST_F(LapValidatorTest, AStuckCarTimesOut) {
  double t = 0, s = 5.0;
  v.start(t, s);
  std::optional<LapRecord> lap;
  for (int i = 0; i < 1100 && !lap; ++i) lap = v.update({t += 0.1, s, 0.0, true});
  ASSERT_TRUE(lap.has_value());
  EXPECT_EQ(lap->count(LapEvent::Kind::Timeout), 1);
  EXPECT_FALSE(lap->valid());
}

}  // namespace
}  // namespace sp::sim

#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

namespace sp::sim {
namespace {

TEST(LapTimeLimit, GrowsWithTheLapPastTheFloor) {
  EXPECT_DOUBLE_EQ(lap_time_limit_s(500.0, 240.0, 2.5), 240.0);
  EXPECT_DOUBLE_EQ(lap_time_limit_s(1057.1, 240.0, 2.5), 1057.1 / 2.5);
  EXPECT_DOUBLE_EQ(lap_time_limit_s(1057.1, 240.0, 0.0), 240.0);  // off: the floor alone
}

// hand_long_lap (1.06 km, a barrier, a stopping lead car) takes the expert 237 s, and every lap
// 1.4 % slower than it failed as "lap longer than 240 s". A 1.06 km lap at 12 kph takes the
// expert over 300 s; it must complete.
TEST(LapTimeLimit, ALongSlowLapIsDrivenNotFailedAsStuck) {
  const Track track(parse_track_spec(R"(name: long_slow
lane_width_m: 4.0
speed_limit_kph: 12
segments:
  - straight: {length_m: 500.0}
  - arc: {radius_m: 10.0, angle_deg: 180}
  - straight: {length_m: 500.0}
  - arc: {radius_m: 10.0, angle_deg: 180}
)",
                                     "long_slow.yaml"));
  SimConfig cfg;
  cfg.seed = 3;
  SimSession session(track, cfg);
  ExpertDriver expert(track, driver_style("normal"));
  std::optional<LapRecord> lap;
  for (int k = 0; k < 60000 && !lap; ++k) lap = session.step(expert.drive(session.ground_truth(), cfg.physics_dt_s)).lap_finished;
  ASSERT_TRUE(lap.has_value());
  EXPECT_TRUE(lap->completed);
  EXPECT_TRUE(lap->valid());
  EXPECT_EQ(lap->count(LapEvent::Kind::Timeout), 0);
  EXPECT_GT(lap->time_s(), cfg.max_lap_time_s);  // longer than the floor, inside the limit
  EXPECT_LT(lap->time_s(), lap_time_limit_s(track.length_m(), cfg.max_lap_time_s, cfg.min_mean_lap_speed_mps));
}

}  // namespace
}  // namespace sp::sim
