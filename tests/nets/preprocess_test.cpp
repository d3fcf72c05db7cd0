#include "nets/preprocess.h"

#include <gtest/gtest.h>

namespace sp::nets {

TEST(Preprocess, CropsConvertsToRgbAndNormalizes) {
  InputSpec spec;  // 320x240 -> 300x240, mean 0.5, std 0.25
  cv::Mat bgr(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  bgr.col(10).setTo(cv::Scalar(255, 0, 51));  // B = 255, R = 51 at column 10
  auto x = to_input(bgr, spec, /*crop_x=*/10);
  EXPECT_EQ(x.sizes(), (std::vector<int64_t>{3, 240, 300}));
  EXPECT_NEAR(x[0][5][0].item<float>(), (0.2F - 0.5F) / 0.25F, 1e-5F);  // R channel first
  EXPECT_NEAR(x[2][5][0].item<float>(), (1.0F - 0.5F) / 0.25F, 1e-5F);  // B last
  EXPECT_NEAR(x[2][5][1].item<float>(), -2.0F, 1e-5F);
  EXPECT_EQ(centre_crop_x(spec), 10);
}

TEST(Preprocess, RefusesWrongFramesAndCrops) {
  InputSpec spec;
  EXPECT_THROW(to_input(cv::Mat(), spec, 10), std::invalid_argument);
  EXPECT_THROW(to_input(cv::Mat(240, 300, CV_8UC3), spec, 0), std::invalid_argument);
  EXPECT_THROW(to_input(cv::Mat(240, 320, CV_8UC1), spec, 0), std::invalid_argument);
  EXPECT_THROW(to_input(cv::Mat(240, 320, CV_8UC3), spec, 21), std::invalid_argument);
}

TEST(Preprocess, TheMotionInputIsEachFrameThenItsDifferenceFromTheFrameBefore) {
  // Three 1x2 "frames" whose channels hold 1, 2, 3 (+10 per frame), and a frame before them.
  auto frames = torch::zeros({3, 3, 1, 2});
  for (int t = 0; t < 3; ++t)
    for (int c = 0; c < 3; ++c) frames[t][c].fill_(10.0F * static_cast<float>(t) + static_cast<float>(c + 1));
  const torch::Tensor before = torch::full({3, 1, 2}, -4.0F);
  InputSpec spec;  // motion_std 1: the plain difference
  const torch::Tensor m = with_motion(frames, before, spec);
  ASSERT_EQ(m.sizes(), (std::vector<int64_t>{3, 6, 1, 2}));
  EXPECT_TRUE(torch::equal(m.narrow(1, 0, 3), frames)) << "the frame itself first";
  EXPECT_TRUE(torch::equal(m[0].narrow(0, 3, 3), frames[0] - before));
  EXPECT_TRUE(torch::equal(m[1].narrow(0, 3, 3), torch::full({3, 1, 2}, 10.0F)));
  EXPECT_TRUE(torch::equal(m[2].narrow(0, 3, 3), torch::full({3, 1, 2}, 10.0F)));
  // No frame before (a sequence's first frame): a zero difference.
  EXPECT_TRUE(torch::equal(with_motion(frames, torch::Tensor(), spec)[0].narrow(0, 3, 3), torch::zeros({3, 1, 2})));
  // Streaming one frame at a time with the last one kept gives the batch answer.
  torch::Tensor last;
  for (int64_t t = 0; t < 3; ++t) {
    const torch::Tensor one = with_motion(frames.narrow(0, t, 1), t == 0 ? before : last, spec);
    EXPECT_TRUE(torch::equal(one[0], m[t])) << "frame " << t;
    last = frames[t];
  }
  // The difference is divided by motion_std, channel by channel; the frame is left alone.
  spec.motion_std = {2.0F, 4.0F, 0.5F};
  const torch::Tensor scaled = with_motion(frames, before, spec);
  EXPECT_TRUE(torch::equal(scaled.narrow(1, 0, 3), frames));
  EXPECT_FLOAT_EQ(scaled[1][3][0][0].item<float>(), 5.0F);
  EXPECT_FLOAT_EQ(scaled[1][4][0][0].item<float>(), 2.5F);
  EXPECT_FLOAT_EQ(scaled[1][5][0][0].item<float>(), 20.0F);
  EXPECT_THROW(with_motion(torch::zeros({2, 6, 1, 2}), torch::Tensor(), spec), std::invalid_argument);
  EXPECT_THROW(with_motion(frames, torch::zeros({3, 2, 2}), spec), std::invalid_argument);
}

}  // namespace sp::nets
