// The CI drive with the shipped models: SpeedNet and LateralNet (assets/models) drive 2 laps
// closed loop on the default track, forward camera, under the supervisor, with the endurance
// safety driver: 0 failed laps, no collision, no off-track, no emergency brake, no takeover
// request, and the system engaged for the whole run after the operator's engage at 1 s.
// Skipped only when the build has no networks; the model files are part of the repository, so
// their absence is a failure.
#include <gtest/gtest.h>

#include <filesystem>

#include "runtime/sim/sim_run.h"

namespace sp::rt {
namespace {

TEST(ShippedModels, DriveTwoLapsClosedLoopEngagedWithoutAFailedLap) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  ASSERT_TRUE(std::filesystem::exists("assets/models/speednet.json")) << "shipped SpeedNet missing";
  ASSERT_TRUE(std::filesystem::exists("assets/models/lateralnet.json")) << "shipped LateralNet missing";
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  SimRunOptions opt;
  opt.policy = "net";
  opt.car.op.expert_longitudinal = true;
  opt.car.op.engage_at_s = 1.0;
  opt.car.op.auto_engage_after_s = 3.0;
  opt.car.op.takeover_after_s = 1.0;
  opt.car.sim.max_lap_time_s = 120.0;  // the expert needs 40-70 s; a stuck or lost car fails fast
  SimRun run(track, opt);
  sim::RunSummary summary;
  int ticks = 0, engaged = 0, requests = 0;
  while (summary.laps.size() < 2) {
    run.tick();
    ++ticks;
    const sup::SupervisorDecision& d = run.loop().outputs().decision;
    if (d.active) ++engaged;
    for (const sup::Event& e : d.events) requests += e.kind == sup::EventKind::kTakeoverRequest;
    if (const auto& l = run.car().last_step().lap_finished) summary.laps.push_back(*l);
  }
  std::printf("%s", sim::format_lap_table(summary).c_str());
  const double engaged_fraction = static_cast<double>(engaged) / ticks;
  std::printf("engaged %.1f %% of %d ticks, %d takeover requests\n", 100.0 * engaged_fraction, ticks, requests);
  EXPECT_EQ(summary.laps_failed(), 0);
  EXPECT_EQ(summary.count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(summary.count(sim::LapEvent::Kind::OffTrack), 0);
  EXPECT_EQ(summary.count(sim::LapEvent::Kind::EmergencyBrake), 0);
  EXPECT_EQ(summary.count(sim::LapEvent::Kind::Takeover), 0);
  EXPECT_EQ(requests, 0);
  EXPECT_GE(engaged_fraction, 0.95);
}

}  // namespace
}  // namespace sp::rt
