// The CI drive with the shipped models: SpeedNet and LateralNet (assets/models) drive 2 laps
// closed loop on the default track, on held-out generated and hand-written tracks and on lanes
// 3 m and 5 m wide, forward camera, under the supervisor, with the endurance
// safety driver: 0 failed laps, no collision, no off-track, no emergency brake, no takeover
// request, and the system engaged for the whole run after the operator's engage at 1 s.
// Skipped only when the build has no networks; the model files are part of the repository, so
// their absence is a failure.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "runtime/sim/sim_run.h"

namespace sp::rt {
namespace {

struct Drive {
  sim::RunSummary summary;
  double engaged_fraction = 0.0;
  int requests = 0;
};

/// Two laps from lap `first_lap` of `seed` (that lap's scenario, appearance and start: the lap
/// an endurance run with the seed drives as its own episode).
Drive drive_two_laps(const std::string& track_file, std::uint64_t seed = 1, int first_lap = 1) {
  const sim::Track track = sim::Track::load(track_file);
  SimRunOptions opt;
  opt.seed = seed;
  opt.car.sim.first_lap = first_lap;
  opt.policy = "net";
  opt.car.op.expert_longitudinal = true;
  opt.car.op.engage_at_s = 1.0;
  opt.car.op.auto_engage_after_s = 3.0;
  opt.car.op.takeover_after_s = 1.0;
  opt.car.sim.max_lap_time_s = 180.0;  // the expert needs 40-90 s; a stuck or lost car fails fast
  SimRun run(track, opt);
  Drive out;
  int ticks = 0, engaged = 0;
  while (out.summary.laps.size() < 2) {
    run.tick();
    ++ticks;
    const sup::SupervisorDecision& d = run.loop().outputs().decision;
    if (d.active) ++engaged;
    for (const sup::Event& e : d.events) out.requests += e.kind == sup::EventKind::kTakeoverRequest;
    if (const auto& l = run.car().last_step().lap_finished) out.summary.laps.push_back(*l);
  }
  std::printf("%s: %s", track_file.c_str(), sim::format_lap_table(out.summary).c_str());
  out.engaged_fraction = static_cast<double>(engaged) / ticks;
  std::printf("engaged %.1f %% of %d ticks, %d takeover requests\n", 100.0 * out.engaged_fraction, ticks,
              out.requests);
  return out;
}

void expect_clean(const Drive& d) {
  EXPECT_EQ(d.summary.laps_failed(), 0);
  EXPECT_EQ(d.summary.count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(d.summary.count(sim::LapEvent::Kind::OffTrack), 0);
  EXPECT_EQ(d.summary.count(sim::LapEvent::Kind::EmergencyBrake), 0);
  EXPECT_EQ(d.summary.count(sim::LapEvent::Kind::Takeover), 0);
  EXPECT_EQ(d.requests, 0);
  EXPECT_GE(d.engaged_fraction, 0.95);
}

TEST(ShippedModels, DriveTwoLapsClosedLoopEngagedWithoutAFailedLap) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  ASSERT_TRUE(std::filesystem::exists("assets/models/speednet.json")) << "shipped SpeedNet missing";
  ASSERT_TRUE(std::filesystem::exists("assets/models/lateralnet.json")) << "shipped LateralNet missing";
  expect_clean(drive_two_laps("assets/tracks/test_track.yaml"));
}

// The first track of the held-out suite (assets/tracks/heldout/README.md: generated, never
// trained on): the same drive and the same checks as on the replica.
TEST(ShippedModels, DriveTwoLapsOnAHeldOutGeneratedTrack) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_two_laps("assets/tracks/heldout/gen_9001.yaml"));
}

// A held-out track written by hand, not by the generator (assets/tracks/heldout/README.md):
// long straights, 12 m half turns, a chicane shifting left, a triangle off the lane centre.
TEST(ShippedModels, DriveTwoLapsOnAHandWrittenHeldOutTrack) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_two_laps("assets/tracks/heldout/hand_long_straights.yaml"));
}

// Lanes narrower and wider than the 4 m of the replica (assets/tracks/heldout/widths/README.md):
// the LateralNet shipped until 24 Dec 2026 (round 1, 4 m lanes only) held the car 0.4-0.6 m off the
// centre of a 5 m lane, and the supervisor asked for a takeover 16 times in 2 endurance laps of
// the 5 m one (seed 4242).
TEST(ShippedModels, DriveTwoLapsOnANarrowAndOnAWideLane) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_two_laps("assets/tracks/heldout/widths/gen_9006_w3.0.yaml"));
  expect_clean(drive_two_laps("assets/tracks/heldout/widths/hand_four_corners_w5.0.yaml"));
}

// Chicanes steeper than the generator's default (assets/tracks/heldout/chicanes/README.md): the
// LateralNet shipped until 24 Dec 2026, late (round 2, tapers of 12-16 m only) lagged the lane in
// the 3.5 m / 10 m taper that begins 1 m after a turn of hand_steep_chicanes and the supervisor
// asked for a takeover on laps 2 and 3 of `endurance --laps 6 --seed 31337`.
TEST(ShippedModels, DriveTwoLapsThroughSteepChicanes) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  expect_clean(drive_two_laps("assets/tracks/heldout/hand/hand_steep_chicanes.yaml", 31337, 2));
}

}  // namespace
}  // namespace sp::rt
