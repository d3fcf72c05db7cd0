// Closed loop on the default track with the oracle policies: the full stack (camera seam,
// tree, supervisor, controllers, gate, physics) drives valid laps, deterministically.
#include <gtest/gtest.h>

#include "app/stack/stack_builder.h"

namespace sp::app {
namespace {

struct LoopRun {
  sim::RunSummary summary;
  std::uint64_t world_hash = 0;
  int engaged_ticks = 0;
};

LoopRun drive_laps(const sim::Track& track, int laps, std::uint64_t seed) {
  StackOptions opt;
  opt.seed = seed;
  opt.camera = "chase";  // the oracle needs no pixels; keeps the suite fast
  opt.op.expert_longitudinal = true;
  opt.op.auto_engage_after_s = 1.0;
  sim::SimConfig sc;
  sc.seed = seed;
  DrivingStack stack(track, sc, StackConfig{}, make_parts(track, opt));
  LoopRun run;
  while (static_cast<int>(run.summary.laps.size()) < laps && stack.session().clock().now_s() < 200.0 * laps) {
    const sim::StepResult& r = stack.tick();
    if (stack.outputs().decision.engaged) ++run.engaged_ticks;
    if (r.lap_finished) run.summary.laps.push_back(*r.lap_finished);
  }
  run.world_hash = stack.session().world().state_hash();
  return run;
}

TEST(ClosedLoop, OracleDrivesTwoValidLapsOnTheDefaultTrack) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  const LoopRun run = drive_laps(track, 2, 1);
  ASSERT_EQ(run.summary.laps.size(), 2u);
  std::printf("%s", sim::format_lap_table(run.summary).c_str());
  EXPECT_EQ(run.summary.laps_failed(), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::OffTrack), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::BarrierViolation), 0);
  // Engaged at t = 1 s by the operator and never handed back: the system drove both laps.
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::Takeover), 0);
  EXPECT_GT(run.engaged_ticks, 0.9 * (run.summary.laps.back().end_t_s * 100.0 - 100.0));
}

TEST(ClosedLoop, SameSeedGivesTheSameRunBitForBit) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  const LoopRun a = drive_laps(track, 1, 7);
  const LoopRun b = drive_laps(track, 1, 7);
  EXPECT_EQ(a.world_hash, b.world_hash);
  ASSERT_EQ(a.summary.laps.size(), 1u);
  EXPECT_EQ(a.summary.laps[0].end_t_s, b.summary.laps[0].end_t_s);
}

}  // namespace
}  // namespace sp::app
