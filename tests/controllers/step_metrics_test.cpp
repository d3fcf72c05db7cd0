#include "controllers/step_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::ctl {
namespace {

TEST(StepMetrics, OvershootSettlingRmsJerkOfAKnownTrace) {
  ControlTrace tr;
  // t = 0..0.5 s at 0.1 s: speed 0, 1.2, 1.05, 1.0, 1.0, 1.0 towards a target of 1.0.
  const double v[] = {0.0, 1.2, 1.05, 1.0, 1.0, 1.0};
  const double a[] = {0.0, 0.5, 0.4, 0.0, 0.0, 0.0};
  for (int k = 0; k < 6; ++k) tr.push(0.1 * k, 1.0, v[k], a[k]);
  const StepMetrics m = step_metrics(tr, 0, tr.size(), 0.0, 1.0, 0.1);
  EXPECT_NEAR(m.overshoot_mps, 0.2, 1e-12);
  ASSERT_TRUE(m.settling_time_s);
  EXPECT_NEAR(*m.settling_time_s, 0.2, 1e-12);  // last outside the band at t = 0.1
  EXPECT_NEAR(m.rms_error_mps, std::sqrt((1.0 + 0.04 + 0.0025) / 6.0), 1e-12);
  EXPECT_NEAR(m.max_jerk_mps3, 5.0, 1e-9);  // 0.5 m/s^2 in 0.1 s
  EXPECT_DOUBLE_EQ(m.final_error_mps, 0.0);
}

TEST(StepMetrics, DownStepOvershootIsBelowTheTargetAndUnsettledIsEmpty) {
  ControlTrace tr;
  const double v[] = {5.0, 3.0, 1.5, 1.6, 1.8};
  for (int k = 0; k < 5; ++k) tr.push(0.1 * k, 2.0, v[k], 0.0);
  const StepMetrics m = step_metrics(tr, 0, tr.size(), 5.0, 2.0, 0.1);
  EXPECT_NEAR(m.overshoot_mps, 0.5, 1e-12);
  EXPECT_FALSE(m.settling_time_s);
  EXPECT_NEAR(m.final_error_mps, 0.2, 1e-12);
}

}  // namespace
}  // namespace sp::ctl
