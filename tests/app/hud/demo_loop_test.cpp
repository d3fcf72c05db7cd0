// Headless demo with a script: the video has one frame per camera frame, the script's quit
// ends the run, and the window image is the HUD size.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "app/hud/demo_loop.h"

namespace sp::hud {
namespace {

TEST(DemoLoop, HeadlessScriptWritesOneVideoFramePerCameraFrame) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  DemoOptions o;
  o.run.policy = "oracle";
  o.run.camera = "chase";
  o.script = rt::OperatorScript::parse("0.5 e\n2.0 o\n3.0 q\n", "test");
  o.video = ::testing::TempDir() + "/demo_test.avi";
  o.screenshot = ::testing::TempDir() + "/demo_test.png";
  o.screenshot_t_s = 2.5;
  const DemoResult r = run_demo(track, o);
  EXPECT_TRUE(r.quit);
  // Ticks 0 .. 299 ran (quit before the tick at t = 3.0); a camera frame every 5th tick.
  EXPECT_EQ(r.video_frames, 60u);
  cv::VideoCapture cap(o.video);
  ASSERT_TRUE(cap.isOpened());
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_COUNT)), 60);
  EXPECT_EQ(static_cast<int>(cap.get(cv::CAP_PROP_FRAME_WIDTH)), 1280);
  const cv::Mat shot = cv::imread(o.screenshot);
  EXPECT_EQ(shot.cols, 1280);
  EXPECT_EQ(shot.rows, 720);
}

}  // namespace
}  // namespace sp::hud
