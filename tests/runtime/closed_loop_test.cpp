// Closed loop on the default track with the oracle policies: the one runtime (camera seam,
// tree, supervisor, controllers, gate, physics) drives valid laps, deterministically, both
// in-process and with the simulated car behind the CAN link.
#include <gtest/gtest.h>

#include "runtime/sim/sim_run.h"

namespace sp::rt {
namespace {

struct LoopRun {
  sim::RunSummary summary;
  std::uint64_t world_hash = 0;
  int engaged_ticks = 0;
  int ticks = 0;
};

LoopRun drive_laps(const sim::Track& track, int laps, std::uint64_t seed, bool over_can = false) {
  SimRunOptions opt;
  opt.seed = seed;
  opt.camera = "chase";  // the oracle needs no pixels; keeps the suite fast
  opt.over_can = over_can;
  opt.car.op.expert_longitudinal = true;
  opt.car.op.engage_at_s = 1.0;
  SimRun run(track, opt);
  LoopRun out;
  while (static_cast<int>(out.summary.laps.size()) < laps && run.session().clock().now_s() < 200.0 * laps) {
    run.tick();
    ++out.ticks;
    if (run.loop().outputs().decision.engaged) ++out.engaged_ticks;
    if (const auto& l = run.car().last_step().lap_finished) out.summary.laps.push_back(*l);
  }
  out.world_hash = run.session().world().state_hash();
  return out;
}

void expect_clean(const LoopRun& run, int laps) {
  ASSERT_EQ(run.summary.laps.size(), static_cast<std::size_t>(laps));
  std::printf("%s", sim::format_lap_table(run.summary).c_str());
  EXPECT_EQ(run.summary.laps_failed(), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::OffTrack), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::BarrierViolation), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::EmergencyBrake), 0);
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::Intervention), 0);
  // Engaged at t = 1 s by the operator and never handed back: the system drove the laps.
  EXPECT_EQ(run.summary.count(sim::LapEvent::Kind::Takeover), 0);
  EXPECT_GT(run.engaged_ticks, 0.98 * (run.ticks - 100));
}

TEST(ClosedLoop, OracleDrivesTwoValidLapsOnTheDefaultTrack) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  expect_clean(drive_laps(track, 2, 1), 2);
}

TEST(ClosedLoop, OverCanTheSameLoopDrivesTheSameLapsWithinTwoPercent) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  const LoopRun direct = drive_laps(track, 2, 3);
  const LoopRun can = drive_laps(track, 2, 3, /*over_can=*/true);
  expect_clean(can, 2);
  ASSERT_EQ(direct.summary.laps.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const double a = direct.summary.laps[i].time_s(), b = can.summary.laps[i].time_s();
    EXPECT_NEAR(b, a, 0.02 * a) << "lap " << i;
  }
}

TEST(ClosedLoop, SameSeedGivesTheSameRunBitForBit) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  const LoopRun a = drive_laps(track, 1, 7);
  const LoopRun b = drive_laps(track, 1, 7);
  EXPECT_EQ(a.world_hash, b.world_hash);
  ASSERT_EQ(a.summary.laps.size(), 1u);
  EXPECT_EQ(a.summary.laps[0].end_t_s, b.summary.laps[0].end_t_s);
  const LoopRun c = drive_laps(track, 1, 7, true);
  const LoopRun d = drive_laps(track, 1, 7, true);
  EXPECT_EQ(c.world_hash, d.world_hash);
}

}  // namespace
}  // namespace sp::rt
