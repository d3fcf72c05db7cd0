// VideoFileSource on a small MJPG .avi written here with cv::VideoWriter: frame count, size,
// deterministic stamps from index / fps, content order, and errors for a missing file.
#include <gtest/gtest.h>

#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "support/temp_dir.h"
#include "vehicle_io/camera/video_file_source.h"

namespace sp::io {
namespace {

class CameraVideoFile : public ::testing::Test {
 protected:
  sp::test::TempDir dir_{"sp_camera"};
  std::filesystem::path path = dir_.path() / "video.avi";
  static constexpr int kFrames = 12;
  static constexpr double kFps = 20.0;

  void SetUp() override {
    cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kFps,
                      cv::Size(64, 48));
    if (!w.isOpened()) GTEST_SKIP() << "this OpenCV build cannot write MJPG .avi";
    for (int i = 0; i < kFrames; ++i) {
      cv::Mat img(48, 64, CV_8UC3, cv::Scalar(0, 0, 0));
      // Brightness encodes the index so the test can check order after JPEG compression.
      img.setTo(cv::Scalar(20 * i, 20 * i, 20 * i));
      w.write(img);
    }
  }
};

TEST_F(CameraVideoFile, DeliversEveryFrameWithDeterministicStamps) {
  VideoFileSource src(VideoFileConfig{path.string()});
  EXPECT_DOUBLE_EQ(src.fps(), kFps);
  int n = 0;
  while (auto f = src.next()) {
    EXPECT_EQ(f->seq, static_cast<std::uint64_t>(n));
    EXPECT_DOUBLE_EQ(f->stamp_s, n / kFps);
    EXPECT_EQ(f->bgr.type(), CV_8UC3);
    EXPECT_EQ(f->bgr.cols, 64);
    EXPECT_NEAR(cv::mean(f->bgr)[0], 20.0 * n, 4.0) << "frame " << n;
    ++n;
  }
  EXPECT_EQ(n, kFrames);
  const FrameSourceStats s = src.stats();
  EXPECT_EQ(s.delivered, static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(s.drop_events, 0u);
  EXPECT_DOUBLE_EQ(s.nominal_period_s, 1.0 / kFps);
}

TEST_F(CameraVideoFile, ResizesAndOverridesFps) {
  VideoFileSource src(VideoFileConfig{path.string(), 10.0, 32, 24});
  const auto f0 = src.next();
  const auto f1 = src.next();
  ASSERT_TRUE(f0 && f1);
  EXPECT_EQ(f1->bgr.size(), cv::Size(32, 24));
  EXPECT_DOUBLE_EQ(f1->stamp_s, 0.1);
}

TEST_F(CameraVideoFile, SameFileGivesTheSameStamps) {
  VideoFileSource a(VideoFileConfig{path.string()});
  VideoFileSource b(VideoFileConfig{path.string()});
  for (int i = 0; i < kFrames; ++i) {
    const auto fa = a.next();
    const auto fb = b.next();
    ASSERT_TRUE(fa && fb);
    EXPECT_EQ(fa->stamp_s, fb->stamp_s);
    EXPECT_EQ(cv::norm(fa->bgr, fb->bgr, cv::NORM_INF), 0.0);
  }
}

TEST(CameraVideoFileErrors, MissingFileAndBadConfigAreRefused) {
  try {
    VideoFileSource src(VideoFileConfig{"no/such/video.avi"});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/video.avi"), std::string::npos);
  }
  EXPECT_THROW(VideoFileSource(VideoFileConfig{""}), std::invalid_argument);
  EXPECT_THROW(VideoFileSource(VideoFileConfig{"x.avi", 0.0, 32, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace sp::io
