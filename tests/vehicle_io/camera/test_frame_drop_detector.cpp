#include <gtest/gtest.h>

#include <cmath>

#include "vehicle_io/camera/frame_drop_detector.h"

namespace sp::io {
namespace {

TEST(CameraFrameDropDetector, CountsGapsLongerThanOneAndAHalfPeriods) {
  FrameDropDetector d(FrameDropConfig{0.05, 1.5});  // 20 Hz
  EXPECT_EQ(d.observe(0.00), 0u);
  EXPECT_EQ(d.observe(0.05), 0u);
  EXPECT_EQ(d.observe(0.12), 0u);  // 1.4 periods: jitter, not a drop
  EXPECT_EQ(d.observe(0.20), 1u);  // 1.6 periods: one frame lost
  EXPECT_EQ(d.observe(0.40), 3u);  // 4 periods: three lost
  EXPECT_EQ(d.drop_events(), 2u);
  EXPECT_EQ(d.frames_missed(), 4u);
}

TEST(CameraFrameDropDetector, NonMonotonicAndNonFiniteStampsAreCountedApart) {
  FrameDropDetector d(FrameDropConfig{0.1, 1.5});
  d.observe(1.0);
  EXPECT_EQ(d.observe(1.0), 0u);
  EXPECT_EQ(d.observe(0.5), 0u);
  EXPECT_EQ(d.observe(std::nan("")), 0u);
  EXPECT_EQ(d.non_monotonic(), 3u);
  EXPECT_EQ(d.observe(1.1), 0u);  // still measured from the last good stamp
  EXPECT_EQ(d.drop_events(), 0u);
}

TEST(CameraFrameDropDetector, RejectsBadConfig) {
  EXPECT_THROW(FrameDropDetector(FrameDropConfig{0.0, 1.5}), std::invalid_argument);
  EXPECT_THROW(FrameDropDetector(FrameDropConfig{0.1, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace sp::io
