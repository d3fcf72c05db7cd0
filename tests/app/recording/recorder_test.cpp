#include "app/recording/recorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nets/dataset/dataset.h"
#include "support/temp_dir.h"

namespace sp::rec {
namespace {
namespace fs = std::filesystem;

TEST(Recorder, OneLapGivesAConsistentDataset) {
  const sp::test::TempDir dir{"sp_record_test"};
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  RecordOptions o;
  o.laps = 1;
  o.seed = 3;  // lap 1 of seed 3 stops behind a lead vehicle
  const RecordSummary s = record_dataset(track, dir.path().string(), o);
  EXPECT_EQ(s.laps, 1);
  EXPECT_EQ(s.laps_valid, 1);
  const data::Dataset ds = data::Dataset::open(dir.path().string());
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

TEST(RecordTracks, FilesFoldersAndListsExpandInOrder) {
  const sp::test::TempDir dir{"sp_record_tracks"};
  fs::create_directories(dir.path() / "gen");
  for (const char* n : {"b.yaml", "a.yml", "notes.md"}) std::ofstream(dir.path() / "gen" / n) << "x";
  std::ofstream(dir.path() / "one.yaml") << "x";
  std::ofstream(dir.path() / "list.txt") << "# generated suite\none.yaml\n\n  gen/b.yaml  \n";
  const auto files = track_files({dir.file("one.yaml"), dir.file("gen"), dir.file("list.txt")});
  ASSERT_EQ(files.size(), 5u);
  EXPECT_EQ(files[0], dir.file("one.yaml"));
  EXPECT_EQ(fs::path(files[1]).filename(), "a.yml") << "a folder's tracks in name order, other files skipped";
  EXPECT_EQ(fs::path(files[2]).filename(), "b.yaml");
  EXPECT_EQ(files[3], dir.file("one.yaml")) << "list entries are relative to the list";
  EXPECT_EQ(files[4], dir.file("gen/b.yaml"));
  EXPECT_THROW(track_files({dir.file("missing.yaml")}), std::invalid_argument);
  std::ofstream(dir.path() / "bad.txt") << "one.yaml\nnope.yaml\n";
  try {
    track_files({dir.file("bad.txt")});
    ADD_FAILURE() << "a list naming a missing track must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2: track"), std::string::npos) << e.what();
  }
  fs::create_directories(dir.path() / "empty");
  EXPECT_THROW(track_files({dir.file("empty")}), std::invalid_argument);
  EXPECT_THROW(track_files({dir.file("gen")}, /*max_tracks=*/1), std::invalid_argument);
}

TEST(RecordTracks, OneDatasetDirectoryAndSeedPerTrack) {
  EXPECT_EQ(track_dataset_dir("out", 3, "gen 7/x"), (fs::path("out") / "003_gen_7_x").string());
  EXPECT_EQ(track_seed(10, 0), 10u);
  EXPECT_EQ(track_seed(10, 4), 14u);
}

}  // namespace
}  // namespace sp::rec
