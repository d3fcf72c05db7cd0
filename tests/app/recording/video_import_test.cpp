#include "app/recording/video_import.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <fstream>

#include "nets/dataset/dataset.h"
#include "support/temp_dir.h"

namespace sp::rec {
namespace {

class VideoImportTest : public ::testing::Test {
 protected:
  sp::test::TempDir dir_{"sp_import_test"};
};

TEST_F(VideoImportTest, ImportsVideoWithInterpolatedSpeedsAndCutsAtStops) {
  // 40 frames at 10 fps, 640x480 (resized on import), a bar moving across.
  const std::string video = dir_.file("drive.avi");
  {
    cv::VideoWriter w(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, {640, 480});
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 40; ++k) {
      cv::Mat f(480, 640, CV_8UC3, cv::Scalar(40, 80, 120));
      cv::rectangle(f, {k * 15, 200, 30, 80}, cv::Scalar(255, 255, 255), cv::FILLED);
      w.write(f);
    }
  }
  // Speed log at 4 Hz: accelerate to 4 m/s, stop at t = 1.5..2.5 s, drive again.
  const std::string log = dir_.file("speed.csv");
  {
    std::ofstream out(log);
    out << "t_s,speed_mps\n";
    const double v[] = {0, 2, 4, 2, 0, 0, 0, 0, 0, 0, 2, 4, 4, 4, 4, 4, 4};
    for (int i = 0; i < 17; ++i) out << i * 0.25 << "," << v[i] << "\n";
  }
  const ImportSummary s = import_video(video, log, dir_.file("ds"));
  EXPECT_EQ(s.frames, 40u);  // t = 0 .. 3.9 s, inside the log's 0 .. 4 s
  EXPECT_EQ(s.sequences, 2u);
  const data::Dataset ds = data::Dataset::open(dir_.file("ds"));
  EXPECT_EQ(ds.meta().source, "import");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_TRUE(ds.info(0).ends_with_stop);
  EXPECT_TRUE(ds.info(1).is_restart);
  EXPECT_EQ(ds.frame_count(), 40u);
  const auto& l = ds.labels(0);
  EXPECT_NEAR(l[1].speed_mps, 0.8, 1e-9);         // t = 0.1: between 0 and 2 at 0.25
  EXPECT_NEAR(l[1].label_speed_mps, 3.2, 1e-9);   // t = 0.6: 4 at 0.5 s, 2 at 0.75 s
  EXPECT_EQ(ds.frame(0, 0).size(), cv::Size(320, 240));
}

TEST_F(VideoImportTest, BadSpeedLogNamesLine) {
  const std::string log = dir_.file("bad.csv");
  std::ofstream(log) << "t_s,speed_mps\n0,1\n0.5,2\n0.4,3\n";
  try {
    (void)read_speed_log(log);
    FAIL();
  } catch (const data::DatasetError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(e.reason().find("increasing"), std::string::npos);
  }
}

}  // namespace
}  // namespace sp::rec
