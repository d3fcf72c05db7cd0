#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <limits>

#include "support/test_tracks.h"
#include "track_sim/expert_run.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

// The barrier at s = 40 m is closed from t = 0 to t = 25 s by schedule.
const std::string kScheduledBarrier = R"(  - type: barrier
    s_m: 40.0
    stop_gap_m: 3.0
    policy: schedule
    schedule:
      - {close_at_s: 0.0, open_at_s: 25.0}
)";

TEST(ExpertDriver, StopsBeforeAClosedBarrierWithAMarginAndRestartsWhenItOpens) {
  const Track track(parse_track_spec(test::oval_yaml(kScheduledBarrier), "oval"));
  SimConfig cfg;
  cfg.randomize_start = false;
  SimSession s(track, cfg);
  ExpertDriver expert(track, driver_style("normal"));
  double min_gap = 1e9;       // front bumper to the arm while the barrier is not open
  double stopped_at_t = -1.0;
  double restarted_at_t = -1.0;
  std::optional<LapRecord> lap;
  for (int i = 0; i < 20000 && !lap; ++i) {
    StepResult r = s.step(expert.drive(s.ground_truth(), cfg.physics_dt_s));
    const GroundTruth g = s.ground_truth();
    const double gap = track.centreline().forward_distance(g.ego_s_m + 2.15, 40.0);
    if (s.scenario().barrier_state(0) != BarrierState::Open && gap > -1.0) min_gap = std::min(min_gap, gap);
    if (stopped_at_t < 0 && g.ego.speed_mps < 0.05 && g.t_s > 1.0) stopped_at_t = g.t_s;
    if (stopped_at_t > 0 && restarted_at_t < 0 && g.ego.speed_mps > 1.0) restarted_at_t = g.t_s;
    lap = r.lap_finished;
  }
  // Stopped in front of the arm, near the planned 3 m gap, never touching it.
  EXPECT_GT(min_gap, 1.5);
  EXPECT_LT(min_gap, 5.0);
  ASSERT_GT(stopped_at_t, 0.0);
  EXPECT_LT(stopped_at_t, 25.0);
  // Restarted only once the barrier had opened (25 s + 2 s swing), and promptly.
  EXPECT_GT(restarted_at_t, 27.0);
  EXPECT_LT(restarted_at_t, 30.0);
  ASSERT_TRUE(lap.has_value());
  EXPECT_TRUE(lap->valid());
  EXPECT_EQ(lap->stops, 1);
}

// The on-policy (DAgger) speed label against the off-policy one: on the expert's own drive (a lap
// of the replica with its barrier stop and standing start), the speed its rollout predicts for
// 0.5 s later is the speed the car has 0.5 s later, up to what the point-mass model leaves out
// (Box2D's tyres, the lap's barrier moving in the meantime).
TEST(ExpertDriver, ItsRolloutPredictsTheSpeedItsOwnDriveReachesHalfASecondLater) {
  const Track track = Track::load(test::kDefaultTrack);
  SimConfig cfg;
  cfg.seed = 3;
  SimSession s(track, cfg);
  ExpertDriver expert(track, driver_style("normal"));
  const int horizon = 50;  // steps of 10 ms
  std::deque<double> predicted;
  double err_sum = 0.0, err_max = 0.0, moving_err_sum = 0.0;
  int n = 0, moving = 0;
  for (int step = 0; step < 6000; ++step) {
    const GroundTruth g = s.ground_truth();
    if (step % 5 == 0) {  // the camera rate
      predicted.push_back(
          expert_speed_after(expert, g, s.world().ego_achieved_accel_mps2(), 0.5, cfg.physics_dt_s, cfg.vehicle));
    } else {
      predicted.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    s.step(expert.drive(g, cfg.physics_dt_s));
    if (predicted.size() > static_cast<std::size_t>(horizon)) {
      const double p = predicted.front();
      predicted.pop_front();
      if (std::isnan(p)) continue;
      // After `horizon` steps the state the prediction was made from is 0.5 s old.
      const double v = s.ground_truth().ego.speed_mps;
      const double e = std::abs(p - v) * 3.6;
      err_sum += e, err_max = std::max(err_max, e), ++n;
      if (v > 1.0) moving_err_sum += e, ++moving;
    }
  }
  ASSERT_GT(n, 1000);
  ASSERT_GT(moving, 800);
  const double mae = err_sum / n;
  RecordProperty("mae_kph", std::to_string(mae));
  RecordProperty("max_kph", std::to_string(err_max));
  EXPECT_LT(mae, 0.1) << "max " << err_max << " kph, moving " << moving_err_sum / moving;
  EXPECT_LT(err_max, 1.0);
}

TEST(ExpertDriver, SpeedProfileRespectsLateralAccelAndTheCap) {
  const Track track = Track::load(test::kDefaultTrack);
  for (const DriverStyle& style : driver_styles()) {
    ExpertDriver e(track, style);
    for (double s = 0; s < track.length_m(); s += 0.5) {
      const double v = e.profile_speed_mps(s);
      const double k = std::abs(track.lane_curvature_1pm(s));
      EXPECT_LE(v * v * k, style.lat_accel_mps2 + 1e-6) << style.name << " at s=" << s;
      EXPECT_LE(v, track.speed_limit_mps(s) + 1e-9);
    }
  }
}

TEST(ExpertDriver, UnknownStyleIsRefused) {
  EXPECT_THROW(driver_style("reckless"), std::invalid_argument);
}

// The issue's acceptance run: 20 valid laps for every style on the default track, seed 7.
class ExpertLaps : public ::testing::TestWithParam<std::string> {};

TEST_P(ExpertLaps, TwentyValidLapsOnTheDefaultTrack) {
  const Track track = Track::load(test::kDefaultTrack);
  ExpertRunOptions opt;
  opt.laps = 20;
  opt.sim.seed = 7;
  opt.style = GetParam();
  const RunSummary run = run_expert_laps(track, opt);
  ASSERT_EQ(run.laps.size(), 20u);
  EXPECT_EQ(run.laps_failed(), 0) << format_lap_table(run);
  EXPECT_EQ(run.count(LapEvent::Kind::Collision), 0);
  // The scenarios really happened: some laps stopped (barrier, triangle or lead vehicle).
  int stops = 0;
  for (const auto& l : run.laps) stops += l.stops;
  EXPECT_GT(stops, 5);
}

INSTANTIATE_TEST_SUITE_P(AllStyles, ExpertLaps, ::testing::Values("calm", "normal", "sporty"));

}  // namespace
}  // namespace sp::sim
