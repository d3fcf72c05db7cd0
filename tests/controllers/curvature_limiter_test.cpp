#include "controllers/curvature_limiter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::ctl {
namespace {

constexpr double kDt = 0.01;

TEST(CurvatureLimits, DefaultsValidateAndBadFieldsAreNamed) {
  EXPECT_EQ(CurvatureLimits{}.validate(), "");
  CurvatureLimits l;
  l.min_speed_mps = 0;
  EXPECT_NE(l.validate().find("min_speed_mps"), std::string::npos);
  l = {};
  l.max_rate_1pmps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(l.validate().find("max_rate_1pmps"), std::string::npos);
}

TEST(CurvatureBound, LateralAccelBoundFallsWithSpeedSquared) {
  const CurvatureLimits l;  // a_lat 3 m/s^2, floor 2 m/s, geometric 0.25 1/m
  EXPECT_NEAR(curvature_bound_1pm(l, 10.0), 0.03, 1e-12);
  EXPECT_NEAR(curvature_bound_1pm(l, 5.0), 0.12, 1e-12);  // 16 m hairpin at 18 kph: r = 8.3 m
  EXPECT_NEAR(curvature_bound_1pm(l, 0.0), 0.25, 1e-12);  // floor: 3/4, geometric limit wins
  EXPECT_NEAR(curvature_bound_1pm(l, 3.0), 0.25, 1e-12);  // 3/9 = 0.33 > geometric
}

TEST(CurvatureLimiter, RequestAboveTheBoundIsClippedAndSoIsTheLateralAccel) {
  const CurvatureLimits l;
  CurvatureLimiterState s;
  CurvatureOutput out;
  for (int k = 0; k < 200; ++k) out = limit_curvature(l, s, 0.2, 10.0, kDt);
  EXPECT_NEAR(out.curvature_1pm, 0.03, 1e-12);
  EXPECT_TRUE(out.bound_limited);
  EXPECT_LE(10.0 * 10.0 * std::abs(out.curvature_1pm), l.max_lateral_accel_mps2 + 1e-12);
  for (int k = 0; k < 200; ++k) out = limit_curvature(l, s, -0.2, 10.0, kDt);
  EXPECT_NEAR(out.curvature_1pm, -0.03, 1e-12);
}

TEST(CurvatureLimiter, RateLimitHoldsOnEveryTick) {
  const CurvatureLimits l;
  CurvatureLimiterState s;
  double prev = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double request = (k / 50) % 2 == 0 ? 0.2 : -0.2;  // bang-bang steering request
    const CurvatureOutput out = limit_curvature(l, s, request, 4.0, kDt);
    EXPECT_LE(std::abs(out.curvature_1pm - prev), l.max_rate_1pmps * kDt + 1e-12) << k;
    prev = out.curvature_1pm;
  }
  const CurvatureOutput first = limit_curvature(l, s = {}, 0.2, 4.0, kDt);
  EXPECT_TRUE(first.rate_limited);
  EXPECT_NEAR(first.curvature_1pm, l.max_rate_1pmps * kDt, 1e-12);
}

TEST(CurvatureLimiter, TightenedBoundIsApproachedAtTheRateLimit) {
  const CurvatureLimits l;
  CurvatureLimiterState s{.curvature_1pm = 0.12};                      // in the hairpin at 5 m/s
  const CurvatureOutput out = limit_curvature(l, s, 0.12, 10.0, kDt);  // speed now 10 m/s
  EXPECT_NEAR(out.curvature_1pm, 0.12 - l.max_rate_1pmps * kDt, 1e-12);
  EXPECT_TRUE(out.bound_limited);
  EXPECT_TRUE(out.rate_limited);
}

TEST(CurvatureLimiter, NonFiniteInputsAndNegativeDtHoldTheLastCurvatureWithAFault) {
  const CurvatureLimits l;
  CurvatureLimiterState s{.curvature_1pm = 0.05};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [req, v, dt] : {std::tuple{nan, 5.0, kDt}, std::tuple{0.1, inf, kDt},
                                   std::tuple{0.1, 5.0, -kDt}, std::tuple{0.1, 5.0, nan}}) {
    const CurvatureOutput out = limit_curvature(l, s, req, v, dt);
    EXPECT_TRUE(out.fault);
    EXPECT_DOUBLE_EQ(out.curvature_1pm, 0.05);
    EXPECT_DOUBLE_EQ(s.curvature_1pm, 0.05);
  }
  const CurvatureOutput zero_dt = limit_curvature(l, s, 0.1, 5.0, 0.0);
  EXPECT_FALSE(zero_dt.fault);
  EXPECT_DOUBLE_EQ(zero_dt.curvature_1pm, 0.05);
}

TEST(SteerAngle, KinematicBicycleInvertsTheCurvature) {
  EXPECT_NEAR(steer_angle_for_curvature_rad(0.125, 2.6), std::atan(0.325), 1e-12);
  EXPECT_DOUBLE_EQ(steer_angle_for_curvature_rad(0.0, 2.6), 0.0);
}

}  // namespace
}  // namespace sp::ctl
