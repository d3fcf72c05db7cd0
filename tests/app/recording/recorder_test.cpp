#include "app/recording/recorder.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "nets/dataset/dataset.h"

namespace sp::rec {
namespace {
namespace fs = std::filesystem;

TEST(Recorder, OneLapGivesAConsistentDataset) {
  const fs::path dir = fs::temp_directory_path() / "sp_record_test";
  fs::remove_all(dir);
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  RecordOptions o;
  o.laps = 1;
  o.seed = 3;  // lap 1 of seed 3 stops behind a lead vehicle
  const RecordSummary s = record_dataset(track, dir.string(), o);
  EXPECT_EQ(s.laps, 1);
  EXPECT_EQ(s.laps_valid, 1);
  const data::Dataset ds = data::Dataset::open(dir.string());
  EXPECT_EQ(ds.frame_count(), s.frames);
  std::size_t drive = 0, lateral = 0;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const auto& labels = ds.labels(i);
    if (ds.info(i).kind == "lateral_aug") {
      lateral += labels.size();
      for (const auto& l : labels) {
        EXPECT_GE(std::abs(l.shift_m), 0.5);
        EXPECT_LE(std::abs(l.shift_m), 1.0);
        // The corrective curvature steers back toward the lane: opposite sign to the shift
        // unless the yaw offset dominates; at least it must differ from the expert's.
        EXPECT_NE(l.curvature_1pm, 0.0);
      }
      continue;
    }
    drive += labels.size();
    // label_speed_mps is the speed 10 frames (0.5 s) later within the sequence.
    for (std::size_t k = 0; k + 10 < labels.size(); ++k)
      ASSERT_DOUBLE_EQ(labels[k].label_speed_mps, labels[k + 10].speed_mps) << ds.info(i).name << " frame " << k;
    for (std::size_t k = 1; k < labels.size(); ++k) ASSERT_NEAR(labels[k].t_s - labels[k - 1].t_s, 0.05, 1e-9);
    if (ds.info(i).ends_with_stop) {
      EXPECT_LT(labels.back().speed_mps, 0.2);
    }
  }
  EXPECT_EQ(lateral, s.lateral_frames);
  EXPECT_GT(lateral, 20u);
  EXPECT_GT(drive, 500u);
  fs::remove_all(dir);
}

TEST(Recorder, CorrectiveCurvatureTurnsBackToTheLane) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  // On the straight at s = 40 m beyond the chicane? Use s = 5 m (straight, no chicane).
  const Eigen::Vector2d c = track.lane_point(5.0);
  const double h = track.lane_heading_rad(5.0);
  const Pose2 left{c.x() - std::sin(h) * 0.8, c.y() + std::cos(h) * 0.8, h};
  const Pose2 right{c.x() + std::sin(h) * 0.8, c.y() - std::cos(h) * 0.8, h};
  EXPECT_LT(lateral_correction_curvature(track, left, 5.0, 5.0), -0.01);  // shifted left: turn right
  EXPECT_GT(lateral_correction_curvature(track, right, 5.0, 5.0), 0.01);
}

}  // namespace
}  // namespace sp::rec
