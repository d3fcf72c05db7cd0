// Same seed, same run: a hash of every Box2D body after N steps (as Box2D's own
// test_determinism does), with the expert driving through the seeded scenarios.
#include <gtest/gtest.h>

#include "support/test_tracks.h"
#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace sp::sim {
namespace {

std::uint64_t hash_after(const Track& track, std::uint64_t seed, int steps) {
  SimConfig cfg;
  cfg.seed = seed;
  SimSession s(track, cfg);
  ExpertDriver expert(track, driver_style("normal"));
  for (int i = 0; i < steps; ++i) s.step(expert.drive(s.ground_truth(), cfg.physics_dt_s));
  return s.world().state_hash();
}

TEST(Determinism, SameSeedGivesTheSameWorldHash) {
  const Track track = Track::load(test::kDefaultTrack);
  const int steps = 6000;  // 60 s: through the chicane, turn 2 and the barrier
  const std::uint64_t a = hash_after(track, 7, steps);
  EXPECT_EQ(a, hash_after(track, 7, steps));
  EXPECT_NE(a, hash_after(track, 8, steps));
}

TEST(Determinism, ClockIsTheStepCount) {
  const Track track = Track::load(test::kDefaultTrack);
  SimSession s(track, SimConfig{});
  for (int i = 0; i < 1000; ++i) s.step({});
  EXPECT_EQ(s.clock().now_us(), 10'000'000);
  EXPECT_EQ(s.step_count(), 1000u);
}

std::string plan_text(const LapPlan& p) {
  std::string out;
  for (const auto& b : p.barriers) out += "b" + std::to_string(b.close) + ":" + std::to_string(b.closed_s) + " ";
  for (const auto& t : p.triangles) out += "t" + std::to_string(t.present) + ":" + std::to_string(t.wait_s) + " ";
  for (const auto& l : p.leads)
    out += "l" + std::to_string(l.present) + ":" + std::to_string(l.speed_mps) + ":" + std::to_string(l.stop_duration_s) + " ";
  return out;
}

// A session that begins at lap k (an endurance episode) draws lap k's plan, numbers its lap k,
// and starts from lap k's own start offset; a session from lap 1 is the run it always was.
TEST(Determinism, ASessionFromLapKHasLapKsScenarioAndNumber) {
  const Track track = Track::load(test::kDefaultTrack);
  SimConfig cfg;
  cfg.seed = 11;
  SimSession run(track, cfg);
  ExpertDriver expert(track, driver_style("normal"));
  std::vector<std::string> plans{plan_text(run.scenario().plan())};
  while (run.laps().laps_done() < 3) {
    if (run.step(expert.drive(run.ground_truth(), cfg.physics_dt_s)).lap_finished)
      plans.push_back(plan_text(run.scenario().plan()));
  }
  ASSERT_EQ(plans.size(), 4u);
  EXPECT_NE(plans[1], plans[2]) << "laps 2 and 3 of seed 11 should differ for this test to mean anything";
  for (int lap = 1; lap <= 3; ++lap) {
    SimConfig from = cfg;
    from.first_lap = lap;
    SimSession episode(track, from);
    EXPECT_EQ(plan_text(episode.scenario().plan()), plans[static_cast<std::size_t>(lap - 1)]) << "lap " << lap;
    EXPECT_EQ(episode.laps().current().index, lap);
    EXPECT_EQ(episode.laps().laps_done(), lap - 1);
  }
  SimSession one(track, cfg);
  EXPECT_EQ(one.world().state_hash(), SimSession(track, cfg).world().state_hash());
  SimConfig second = cfg;
  second.first_lap = 2;
  EXPECT_NE(SimSession(track, second).world().state_hash(), one.world().state_hash())
      << "each episode has its own start offset";
  SimConfig bad = cfg;
  bad.first_lap = 0;
  EXPECT_THROW(SimSession(track, bad), std::invalid_argument);
}

}  // namespace
}  // namespace sp::sim
