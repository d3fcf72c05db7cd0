#include "plot/axis_ticks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::plot {
namespace {

TEST(NiceTicks, StepsAreOneTwoFiveAndCoverTheRange) {
  const AxisTicks t = nice_ticks(0.0, 55.0, 8);
  EXPECT_DOUBLE_EQ(t.step, 10.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 60.0);
  EXPECT_EQ(t.values.size(), 7u);
  const AxisTicks u = nice_ticks(-3.7, 2.2, 6);
  EXPECT_DOUBLE_EQ(u.step, 1.0);
  EXPECT_LE(u.lo, -3.7);
  EXPECT_GE(u.hi, 2.2);
  EXPECT_DOUBLE_EQ(nice_ticks(0.0, 0.9, 5).step, 0.2);
  EXPECT_DOUBLE_EQ(nice_ticks(0.0, 2.3, 5).step, 0.5);
}

TEST(NiceTicks, DegenerateAndNonFiniteRangesStayDrawable) {
  const AxisTicks flat = nice_ticks(3.0, 3.0);
  EXPECT_LT(flat.lo, 3.0);
  EXPECT_GT(flat.hi, 3.0);
  const AxisTicks bad = nice_ticks(NAN, 1.0);
  EXPECT_TRUE(std::isfinite(bad.lo) && std::isfinite(bad.hi) && bad.hi > bad.lo);
  const AxisTicks swapped = nice_ticks(10.0, 0.0);
  EXPECT_DOUBLE_EQ(swapped.lo, 0.0);
}

TEST(FormatTick, UsesJustEnoughDecimals) {
  EXPECT_EQ(format_tick(10.0, 10.0), "10");
  EXPECT_EQ(format_tick(0.4, 0.2), "0.4");
  EXPECT_EQ(format_tick(-3.5, 0.5), "-3.5");
  EXPECT_EQ(format_tick(0.25, 0.25), "0.25");
}

}  // namespace
}  // namespace sp::plot
