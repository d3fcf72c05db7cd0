// `record` interrupted (Ctrl-C polls RecordOptions::should_stop) and `record`/`import` into a
// folder that is not theirs (issue 15, "nothing lost").
#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

#include "app/recording/recorder.h"
#include "app/recording/video_import.h"
#include "nets/dataset/dataset.h"
#include "support/temp_dir.h"

namespace sp::rec {
namespace {
namespace fs = std::filesystem;

TEST(RecordStop, AStopMidLapEndsWithAValidDatasetOfEverythingRecorded) {
  const sp::test::TempDir dir{"sp_record_stop_test"};
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  RecordOptions o;
  o.laps = 3;
  o.seed = 3;
  int polls = 0;
  o.should_stop = [&] { return ++polls > 4000; };  // 40 s of simulation at 100 Hz: inside lap 1
  const RecordSummary s = record_dataset(track, dir.path().string(), o);
  EXPECT_TRUE(s.interrupted);
  EXPECT_LT(s.laps, 3);
  EXPECT_GT(s.frames, 500u);  // ~40 s at 20 Hz, plus lateral_aug frames
  const data::Dataset ds = data::Dataset::open(dir.path().string());
  EXPECT_EQ(ds.frame_count(), s.frames);  // every frame counted in the summary is in the dataset
  EXPECT_EQ(ds.size(), s.sequences);
  EXPECT_TRUE(ds.partial_sequences().empty());
  // The last drive frame's label is held (no frame 0.5 s later), as at a normal end.
  std::size_t last_drive = 0;
  for (std::size_t i = 0; i < ds.size(); ++i)
    if (ds.info(i).kind == "drive") last_drive = i;
  const auto& l = ds.labels(last_drive);
  EXPECT_DOUBLE_EQ(l.back().label_speed_mps, l.back().speed_mps);
}

// Reproducer: `record --out DIR` into a non-empty folder without dataset.json deleted what was
// there. Refused before the first frame; the folder is untouched.
TEST(RecordStop, RecordIntoANonEmptyFolderIsRefusedAndNothingIsDeleted) {
  const sp::test::TempDir dir{"sp_record_nonempty_test"};
  fs::create_directories(dir.path() / "seq_000000");
  std::ofstream(dir.path() / "seq_000000" / "keep.jpg") << "a photo";
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  RecordOptions o;
  o.laps = 1;
  EXPECT_THROW((void)record_dataset(track, dir.path().string(), o), std::runtime_error);
  EXPECT_TRUE(fs::exists(dir.path() / "seq_000000" / "keep.jpg"));
  EXPECT_FALSE(fs::exists(dir.path() / "dataset.json"));
  // import goes through the same writer.
  std::ofstream(dir.path() / "log.csv") << "t_s,speed_mps\n0,1\n1,1\n";
  {
    cv::VideoWriter w(dir.file("v.avi"), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, {320, 240});
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 5; ++k) w.write(cv::Mat(240, 320, CV_8UC3, cv::Scalar(k * 40, 90, 30)));
  }
  try {
    (void)import_video(dir.file("v.avi"), dir.file("log.csv"), dir.path().string());
    ADD_FAILURE() << "import into a non-empty folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not empty and holds no dataset"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir.path() / "seq_000000" / "keep.jpg"));
}

}  // namespace
}  // namespace sp::rec
