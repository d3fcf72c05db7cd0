// record --policy net (on-policy relabelling, DAgger) with the shipped networks: the networks
// drive, the expert labels the states they reach.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/recording/recorder.h"
#include "nets/dataset/dataset.h"
#include "runtime/sim/sim_run.h"
#include "support/temp_dir.h"

namespace sp::rec {
namespace {

struct Visit {
  sim::GroundTruth truth;
  data::FrameLabel label;
};

TEST(Dagger, TheNetworksDriveAndEveryFrameCarriesTheExpertsCommandForTheStateItWasTakenIn) {
  if (!rt::net_policy_built()) GTEST_SKIP() << "built without nets/: no net policy";
  const sp::test::TempDir dir{"sp_dagger_test"};
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  RecordOptions o;
  o.laps = 1;
  o.seed = 3;  // lap 1 of seed 3 stops behind a lead vehicle
  o.policy = "net";
  o.lateral_aug = false;
  std::vector<Visit> visits;
  o.on_frame = [&](const sim::GroundTruth& g, const data::FrameLabel& l) { visits.push_back({g, l}); };
  const RecordSummary s = record_dataset(track, dir.path().string(), o);
  ASSERT_EQ(s.laps, 1);
  EXPECT_EQ(s.laps_valid, 1);
  EXPECT_EQ(s.lateral_frames, 0u);
  ASSERT_EQ(visits.size(), s.frames);
  ASSERT_GT(s.frames, 600u);
  // On policy: the networks drove (the safety driver only for the first second and any takeover).
  EXPECT_GT(double(s.engaged_frames), 0.9 * double(s.frames)) << s.engaged_frames << " of " << s.frames;

  const sim::VehicleParams vehicle;
  double relabelled_kph = 0.0;  // how far the label is from what the networks' drive then measured
  std::size_t compared = 0;
  for (std::size_t k = 0; k < visits.size(); ++k) {
    const auto& [g, l] = visits[k];
    // The label is of the visited state: its speed, place and time.
    ASSERT_EQ(l.speed_mps, g.ego.speed_mps) << "frame " << k;
    ASSERT_EQ(l.s_m, g.ego_s_m);
    ASSERT_EQ(l.t_s, g.t_s);
    // The expert's steering there: its pure pursuit from that pose, whatever the networks did.
    ASSERT_NEAR(l.curvature_1pm, lateral_correction_curvature(track, g.ego.pose, g.ego_s_m, g.ego.speed_mps), 1e-12)
        << "frame " << k;
    // Its speed 0.5 s on is one the car can reach from there.
    ASSERT_GE(l.label_speed_mps, 0.0);
    ASSERT_LE(l.label_speed_mps, g.ego.speed_mps + 0.5 * vehicle.max_accel_mps2 + 1e-9);
    ASSERT_GE(l.label_speed_mps, g.ego.speed_mps - 0.5 * vehicle.max_brake_mps2 - 1e-9);
    if (k + 10 < visits.size() && visits[k + 10].label.lap == l.lap) {
      relabelled_kph += std::abs(l.label_speed_mps - visits[k + 10].truth.ego.speed_mps) * 3.6;
      ++compared;
    }
  }
  // Relabelled, not copied: the networks do not drive exactly like the expert would from there.
  ASSERT_GT(compared, 500u);
  EXPECT_GT(relabelled_kph / double(compared), 0.05);

  // What was written is what was labelled, frame for frame, in sequences the trainer reads.
  const data::Dataset ds = data::Dataset::open(dir.path().string());
  EXPECT_EQ(ds.frame_count(), s.frames);
  std::size_t k = 0;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    EXPECT_EQ(ds.info(i).kind, "drive");
    for (const auto& l : ds.labels(i)) {
      ASSERT_LT(k, visits.size());
      EXPECT_NEAR(l.label_speed_mps, visits[k].label.label_speed_mps, 1e-6);
      EXPECT_NEAR(l.curvature_1pm, visits[k].label.curvature_1pm, 1e-6);
      ++k;
    }
  }
  EXPECT_EQ(k, visits.size());
  EXPECT_EQ(ds.meta().id.rfind("sim-dagger-paper_test_track-seed3-laps1-", 0), 0u) << ds.meta().id;
}

TEST(Dagger, OptionsThatDoNotApplyOnPolicyAreRefusedWithTheReason) {
  RecordOptions o;
  o.policy = "net";
  EXPECT_NE(o.validate().find("lateral augmentation is for the expert's data"), std::string::npos) << o.validate();
  o.lateral_aug = false;
  EXPECT_EQ(o.validate(), "");
  o.randomize_appearance = false;
  EXPECT_NE(o.validate().find("--no-appearance-random"), std::string::npos);
  o.randomize_appearance = true;
  o.policy = "robot";
  EXPECT_NE(o.validate().find("--policy must be expert or net"), std::string::npos);
}

}  // namespace
}  // namespace sp::rec
