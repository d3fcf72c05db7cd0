// The horizontal flip on a hand-built frame and label: pixels land at the mirrored column, the
// signed lateral labels change sign, the speed labels do not, and the per-item draw is
// reproducible with the requested share.
#include "nets/dataset/augment_flip.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "nets/dataset/augment_config.h"

namespace sp::data {
namespace {

TEST(Flip, MirrorsTheImageColumnForColumn) {
  // 320x240 grey frame, a red block at columns [10, 40) on the left, a blue pixel at (5, 300).
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar::all(90));
  cv::rectangle(img, cv::Rect(10, 100, 30, 20), cv::Scalar(0, 0, 255), cv::FILLED);
  img.at<cv::Vec3b>(5, 300) = {255, 0, 0};
  const cv::Mat before = img.clone();
  const cv::Mat f = flip_frame(img);
  ASSERT_EQ(f.size(), img.size());
  ASSERT_EQ(f.type(), img.type());
  EXPECT_EQ(cv::norm(img, before, cv::NORM_INF), 0.0) << "input untouched";
  // Column x goes to 319 - x: the block is now at [280, 310), the blue pixel at column 19.
  EXPECT_EQ(f.at<cv::Vec3b>(110, 295), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(f.at<cv::Vec3b>(110, 280), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(f.at<cv::Vec3b>(110, 309), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(f.at<cv::Vec3b>(110, 279), cv::Vec3b(90, 90, 90));
  EXPECT_EQ(f.at<cv::Vec3b>(110, 20), cv::Vec3b(90, 90, 90)) << "nothing left where the block was";
  EXPECT_EQ(f.at<cv::Vec3b>(5, 19), cv::Vec3b(255, 0, 0));
  for (int y = 0; y < 240; y += 7)
    for (int x = 0; x < 320; x += 3) ASSERT_EQ(f.at<cv::Vec3b>(y, x), img.at<cv::Vec3b>(y, 319 - x)) << x << "," << y;
  EXPECT_EQ(cv::norm(flip_frame(f), img, cv::NORM_INF), 0.0) << "flipping twice gives the frame back";
}

TEST(Flip, NegatesTheSignedLateralLabelsAndKeepsTheSpeedLabels) {
  FrameLabel l;
  l.frame = 7;
  l.t_s = 12.35;
  l.speed_mps = 6.5;
  l.accel_mps2 = -1.25;
  l.label_speed_mps = 5.75;
  l.target_speed_mps = 6.0;
  l.curvature_1pm = 0.0625;    // a left turn
  l.steer_rad = 0.11;
  l.s_m = 81.5;
  l.lateral_m = 0.4;           // left of the lane centre
  l.heading_err_rad = -0.03;
  l.stop_dist_m = 17.0;
  l.stop_cause = "barrier";
  l.barrier_state = "closing";
  l.lap = 3;
  l.scenario_id = "B1T0L0";
  l.shift_m = -0.75;
  l.yaw_offset_rad = 0.08;
  const FrameLabel f = flip_label(l);
  EXPECT_EQ(f.curvature_1pm, -0.0625) << "a right turn on the mirrored track";
  EXPECT_EQ(f.steer_rad, -0.11);
  EXPECT_EQ(f.lateral_m, -0.4);
  EXPECT_EQ(f.heading_err_rad, 0.03);
  EXPECT_EQ(f.shift_m, 0.75);
  EXPECT_EQ(f.yaw_offset_rad, -0.08);
  EXPECT_EQ(f.speed_mps, 6.5);
  EXPECT_EQ(f.accel_mps2, -1.25);
  EXPECT_EQ(f.label_speed_mps, 5.75) << "SpeedNet's label is the same for the mirror image";
  EXPECT_EQ(f.target_speed_mps, 6.0);
  EXPECT_EQ(f.stop_dist_m, 17.0);
  EXPECT_EQ(f.stop_cause, "barrier");
  EXPECT_EQ(f.barrier_state, "closing");
  EXPECT_EQ(f.s_m, 81.5);
  EXPECT_EQ(f.t_s, 12.35);
  EXPECT_EQ(f.frame, 7);
  EXPECT_EQ(f.lap, 3);
  EXPECT_EQ(f.scenario_id, "B1T0L0");
  const FrameLabel back = flip_label(f);
  EXPECT_EQ(back.curvature_1pm, l.curvature_1pm);
  EXPECT_EQ(back.lateral_m, l.lateral_m);
  EXPECT_EQ(back.heading_err_rad, l.heading_err_rad);
}

TEST(Flip, DrawIsReproducibleWithTheRequestedShare) {
  int flipped = 0;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    const bool a = flip_drawn(7, 2, i, 0.5);
    EXPECT_EQ(a, flip_drawn(7, 2, i, 0.5));
    flipped += a ? 1 : 0;
  }
  EXPECT_NEAR(flipped / 4000.0, 0.5, 0.03);
  int other_epoch_differs = 0;
  for (std::uint64_t i = 0; i < 200; ++i) other_epoch_differs += flip_drawn(7, 2, i, 0.5) != flip_drawn(7, 3, i, 0.5);
  EXPECT_GT(other_epoch_differs, 50) << "redrawn every epoch";
  for (std::uint64_t i = 0; i < 100; ++i) {
    EXPECT_FALSE(flip_drawn(7, 1, i, 0.0));
    EXPECT_TRUE(flip_drawn(7, 1, i, 1.0));
  }
}

TEST(Flip, ConfigRefusesAProbabilityOutsideZeroOne) {
  AugmentConfig c;
  EXPECT_EQ(c.validate(), "");
  c.flip.probability = 1.5;
  EXPECT_EQ(c.validate(), "flip.probability must be in [0, 1]");
  c.flip.probability = -0.1;
  EXPECT_NE(c.validate(), "");
}

}  // namespace
}  // namespace sp::data
