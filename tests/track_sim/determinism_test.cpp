// Same seed, same run: a hash of every Box2D body after N steps (as Box2D's own
// test_determinism does), with the expert driving through the seeded scenarios.
#include <gtest/gtest.h>

#include "support/test_tracks.h"
#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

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

}  // namespace
}  // namespace sp::sim
