#include "nets/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::nets {

TEST(Metrics, CentralAccelOfARampIsItsSlopeEverywhere) {
  std::vector<double> v;
  for (int k = 0; k < 60; ++k) v.push_back(2.0 + 0.05 * k);  // 1 m/s^2 at 20 Hz
  for (double a : central_accel(v, 0.05)) EXPECT_NEAR(a, 1.0, 1e-9);
  for (std::size_t k = 1; k < v.size(); ++k) EXPECT_NEAR(frame_accel(v, 0.05)[k], 1.0, 1e-9);
  EXPECT_TRUE(std::isnan(frame_accel(v, 0.05)[0]));
}

TEST(Metrics, CentralAccelUsesTheOneSecondWindow) {
  // A single 1 m/s spike at frame 20 (20 Hz): the +-0.5 s window (10 frames) sees it only at
  // frames 10 and 30, where it contributes +-1 m/s over 1 s.
  std::vector<double> v(41, 0.0);
  v[20] = 1.0;
  auto a = central_accel(v, 0.05, 1.0);
  EXPECT_NEAR(a[10], 1.0, 1e-9);
  EXPECT_NEAR(a[30], -1.0, 1e-9);
  EXPECT_NEAR(a[20], 0.0, 1e-9);
  EXPECT_NEAR(frame_accel(v, 0.05)[20], 20.0, 1e-9);  // camera rate: 1 m/s in 50 ms
  EXPECT_THROW(central_accel(v, 0.0), std::invalid_argument);
}

TEST(Metrics, MaeSkipsNonFinitePairs) {
  MaeAccumulator m;
  EXPECT_TRUE(std::isnan(m.mean()));
  m.add(1.0, 3.0);
  m.add(std::numeric_limits<double>::quiet_NaN(), 0.0);
  m.add(2.0, 1.0);
  EXPECT_EQ(m.count(), 2U);
  EXPECT_DOUBLE_EQ(m.mean(), 1.5);
}

}  // namespace sp::nets
