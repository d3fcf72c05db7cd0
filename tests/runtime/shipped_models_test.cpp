// The CI drive with the shipped models: SpeedNet and LateralNet (assets/models) drive 2 laps
// closed loop on the default track, on held-out generated and hand-written tracks and on lanes
// 3 m and 5 m wide, forward camera, under the supervisor, as `speedpilot endurance` drives them
// (each lap an episode from its standing start, the endurance safety driver): 0 failed laps, no
// collision, no off-track, no emergency brake, no takeover request, no takeover, no stop the
// expert would not make, and the system engaged for the whole run after the operator's engage
// at 1 s. Skipped only when the build has no networks; the model files are part of the
// repository, so their absence is a failure.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/endurance/endurance.h"

namespace sp::rt {
namespace {

/// Laps 1..`laps` of `seed` as `speedpilot endurance --laps N --seed S --track FILE` drives them.
app::EnduranceResult drive_laps(const std::string& track_file, int laps = 2, std::uint64_t seed = 1) {
  const sim::Track track = sim::Track::load(track_file);
  app::EnduranceOptions opt;
  opt.laps = laps;
  opt.run.seed = seed;
  opt.run.policy = "net";
  opt.run.car.op = safety_driver_operator();
  opt.run.car.sim.max_lap_time_s = 180.0;  // the expert needs 40-90 s; a stuck or lost car fails fast
  const app::EnduranceResult r = app::run_endurance(track, opt);
  std::printf("%s:\n%s", track_file.c_str(), app::endurance_table(r).c_str());
  std::printf("engaged %.1f %%, %d takeover requests, %d unexplained stops\n", 100.0 * r.engaged_fraction,
              r.takeover_requests(), r.unexplained_stops());
  return r;
}

void expect_clean(const app::EnduranceResult& r) {
  using K = sim::LapEvent::Kind;
  EXPECT_EQ(r.run.laps_failed(), 0);
  EXPECT_EQ(r.run.count(K::Collision), 0);
  EXPECT_EQ(r.run.count(K::OffTrack), 0);
  EXPECT_EQ(r.run.count(K::EmergencyBrake), 0);
  EXPECT_EQ(r.run.count(K::Takeover), 0);
  EXPECT_EQ(r.takeover_requests(), 0);
  EXPECT_EQ(r.unexplained_stops(), 0);
  EXPECT_GE(r.engaged_fraction, 0.95);
}

TEST(ShippedModels, DriveTwoLapsClosedLoopEngagedWithoutAFailedLap) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  ASSERT_TRUE(std::filesystem::exists("assets/models/speednet.json")) << "shipped SpeedNet missing";
  ASSERT_TRUE(std::filesystem::exists("assets/models/lateralnet.json")) << "shipped LateralNet missing";
  expect_clean(drive_laps("assets/tracks/test_track.yaml"));
}

// The first track of the held-out suite (assets/tracks/heldout/README.md: generated, never
// trained on): the same drive and the same checks as on the replica.
TEST(ShippedModels, DriveTwoLapsOnAHeldOutGeneratedTrack) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_laps("assets/tracks/heldout/gen_9001.yaml"));
}

// A held-out track written by hand, not by the generator (assets/tracks/heldout/README.md):
// long straights, 12 m half turns, a chicane shifting left, a triangle off the lane centre.
TEST(ShippedModels, DriveTwoLapsOnAHandWrittenHeldOutTrack) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_laps("assets/tracks/heldout/hand_long_straights.yaml"));
}

// Lanes narrower and wider than the 4 m of the replica (assets/tracks/heldout/widths/README.md):
// the LateralNet shipped until 24 Dec 2026 (round 1, 4 m lanes only) held the car 0.4-0.6 m off the
// centre of a 5 m lane, and the supervisor asked for a takeover 16 times in 2 endurance laps of
// the 5 m one (seed 4242).
TEST(ShippedModels, DriveTwoLapsOnANarrowAndOnAWideLane) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_laps("assets/tracks/heldout/widths/gen_9006_w3.0.yaml"));
  expect_clean(drive_laps("assets/tracks/heldout/widths/hand_four_corners_w5.0.yaml"));
}

// Chicanes steeper than the generator's default (assets/tracks/heldout/chicanes/README.md): the
// LateralNet shipped until 24 Dec 2026, late (round 2, tapers of 12-16 m only) lagged the lane in
// the 3.5 m / 10 m taper that begins 1 m after a turn of hand_steep_chicanes and the supervisor
// asked for a takeover on laps 2 and 3 of `endurance --laps 6 --seed 31337` (laps 1-3 here).
TEST(ShippedModels, DriveTwoLapsThroughSteepChicanes) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_laps("assets/tracks/heldout/hand/hand_steep_chicanes.yaml", 3, 31337));
}

}  // namespace
}  // namespace sp::rt
