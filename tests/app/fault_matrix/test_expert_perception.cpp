// ExpertPerception: frames at the camera rate with changing content, outputs published one
// inference latency later with the capture stamp.
#include <gtest/gtest.h>

#include <stdexcept>

#include "app/faults/expert_perception.h"

namespace sp::app {
namespace {

TEST(ExpertPerception, FramesAtCameraRateOutputsAfterLatency) {
  ExpertPerception p({/*frame_period_ticks=*/5, /*latency_ticks=*/5});
  std::uint64_t last_hash = 0;
  for (int k = 0; k < 40; ++k) {
    const double t = k * 0.01;
    const PerceptionSample& s = p.step(t, /*target=*/k * 1.0, /*curvature=*/k * 0.001);
    EXPECT_EQ(s.frame.sequence, static_cast<std::uint64_t>(k / 5 + 1));
    EXPECT_NEAR(s.frame.stamp_s, (k / 5) * 0.05, 1e-12);
    if (k % 5 == 0) {
      EXPECT_NE(s.frame.content_hash, last_hash);
      last_hash = s.frame.content_hash;
    }
    if (k < 5) {
      EXPECT_EQ(s.nets.target_speed_mps, 0.0) << "nothing published before the latency";
    } else {
      const int captured = (k - 5) / 5 * 5;  // the frame whose outputs are out by now
      EXPECT_EQ(s.nets.target_speed_mps, captured * 1.0) << k;
      EXPECT_NEAR(s.nets.curvature_1pm, captured * 0.001, 1e-12);
      EXPECT_NEAR(s.nets.speed_stamp_s, captured * 0.01, 1e-12);
      EXPECT_EQ(s.nets.speed_stamp_s, s.nets.curvature_stamp_s);
    }
  }
}

TEST(ExpertPerception, ZeroLatencyPublishesOnTheCaptureTick) {
  ExpertPerception p({/*frame_period_ticks=*/2, /*latency_ticks=*/0});
  EXPECT_EQ(p.step(0.0, 3.0, 0.1).nets.target_speed_mps, 3.0);
  EXPECT_EQ(p.step(0.01, 4.0, 0.1).nets.target_speed_mps, 3.0);  // no frame on this tick
  EXPECT_EQ(p.step(0.02, 5.0, 0.1).nets.target_speed_mps, 5.0);
}

TEST(ExpertPerception, RefusesABadConfig) {
  EXPECT_THROW(ExpertPerception({0, 5}), std::invalid_argument);
  EXPECT_THROW(ExpertPerception({5, -1}), std::invalid_argument);
  EXPECT_EQ(PerceptionConfig{}.validate(), "");
}

}  // namespace
}  // namespace sp::app
