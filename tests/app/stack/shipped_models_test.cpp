// The CI drive with the shipped models: SpeedNet and LateralNet (assets/models) drive 2 laps
// closed loop on the default track, forward camera, under the supervisor: 0 failed laps, no
// collision, no off-track, no emergency brake. Skipped only when the build has no networks; the
// model files are part of the repository, so their absence is a failure.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/stack/stack_builder.h"

namespace sp::app {
namespace {

TEST(ShippedModels, DriveTwoLapsClosedLoopWithoutAFailedLap) {
  if (!net_policy_built()) GTEST_SKIP() << "built without nets (SPEEDPILOT_BUILD_NETS=OFF)";
  ASSERT_TRUE(std::filesystem::exists("assets/models/speednet.json")) << "shipped SpeedNet missing";
  ASSERT_TRUE(std::filesystem::exists("assets/models/lateralnet.json")) << "shipped LateralNet missing";
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  StackOptions opt;
  opt.policy = "net";
  opt.op.expert_longitudinal = true;
  opt.op.auto_engage_after_s = 1.0;
  sim::SimConfig sc;
  sc.max_lap_time_s = 120.0;  // the expert needs 40-70 s; a stuck or lost car fails fast
  DrivingStack stack(track, sc, StackConfig{}, make_parts(track, opt));
  sim::RunSummary run;
  while (run.laps.size() < 2) {
    const sim::StepResult& r = stack.tick();
    if (r.lap_finished) run.laps.push_back(*r.lap_finished);
  }
  std::printf("%s", sim::format_lap_table(run).c_str());
  EXPECT_EQ(run.laps_failed(), 0);
  EXPECT_EQ(run.count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(run.count(sim::LapEvent::Kind::OffTrack), 0);
  EXPECT_EQ(run.count(sim::LapEvent::Kind::EmergencyBrake), 0);
}

}  // namespace
}  // namespace sp::app
