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

}  // namespace sp::nets
