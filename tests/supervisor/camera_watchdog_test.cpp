#include "supervisor/camera_watchdog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "support/harness.h"

namespace sp::sup {
namespace {

using test::camera_frame;
using test::kTick_s;

// Runs `ticks` supervisor ticks with frames from `frame_at` and returns the last faults.
template <typename FrameAt>
FaultSet run(CameraWatchdog& w, int first, int ticks, FrameAt frame_at) {
  FaultSet f;
  for (int k = first; k < first + ticks; ++k) f = w.update(k * kTick_s, frame_at(k));
  return f;
}

TEST(SupCameraWatchdog, HealthyTwentyHertzCameraHasNoFault) {
  CameraWatchdog w(CameraWatchdogLimits{});
  EXPECT_FALSE(run(w, 0, 500, [](int k) { return camera_frame(k); }).any());
  EXPECT_NEAR(w.filtered_rate_hz(), 20.0, 1e-6);
}

TEST(SupCameraWatchdog, NoFrameYetIsStale) {
  CameraWatchdog w(CameraWatchdogLimits{});
  EXPECT_TRUE(w.update(0.0, FrameMeta{}).test(Fault::kCameraStale));
}

TEST(SupCameraWatchdog, StalledCameraTurnsStaleAfterStaleAge) {
  CameraWatchdog w(CameraWatchdogLimits{});
  run(w, 0, 100, [](int k) { return camera_frame(k); });
  const FrameMeta last = camera_frame(99);  // stamp 0.95 s
  EXPECT_FALSE(run(w, 100, 20, [&](int) { return last; }).test(Fault::kCameraStale));  // age 0.24
  EXPECT_TRUE(run(w, 120, 2, [&](int) { return last; }).test(Fault::kCameraStale));   // age 0.26
}

TEST(SupCameraWatchdog, IdenticalContentOnNewFramesIsFrozen) {
  const CameraWatchdogLimits l;
  CameraWatchdog w(l);
  run(w, 0, 100, [](int k) { return camera_frame(k); });
  const auto frozen = [](int k) {
    FrameMeta f = camera_frame(k);
    f.content_hash = 42;
    return f;
  };
  // The first frozen frame differs from its predecessor; then repeats count up.
  EXPECT_FALSE(run(w, 100, l.frozen_repeats * 5, frozen).test(Fault::kCameraFrozen));
  EXPECT_TRUE(run(w, 100 + l.frozen_repeats * 5, 5, frozen).test(Fault::kCameraFrozen));
  EXPECT_FALSE(run(w, 200, 5, [](int k) { return camera_frame(k); }).test(Fault::kCameraFrozen))
      << "clears on fresh content";
}

TEST(SupCameraWatchdog, HalfFrameRateIsDetectedButOneDropIsTolerated) {
  CameraWatchdog w(CameraWatchdogLimits{});
  run(w, 0, 100, [](int k) { return camera_frame(k); });
  // One dropped frame: seq 22 never arrives, frame 21 stays newest for two periods.
  const auto one_drop = [](int k) { return camera_frame(k >= 105 && k < 110 ? 100 : k); };
  EXPECT_FALSE(run(w, 100, 100, one_drop).any());

  CameraWatchdog half(CameraWatchdogLimits{});
  run(half, 0, 100, [](int k) { return camera_frame(k); });
  const auto ten_hz = [](int k) { return camera_frame(k, 10); };
  EXPECT_TRUE(run(half, 100, 60, ten_hz).test(Fault::kCameraRateLow));
  EXPECT_LT(half.filtered_rate_hz(), 15.0);
}

TEST(SupCameraWatchdog, FutureOrBackwardStampsAreInvalidAndDoNotRefresh) {
  CameraWatchdog w(CameraWatchdogLimits{});
  run(w, 0, 100, [](int k) { return camera_frame(k); });
  FrameMeta future = camera_frame(100);
  future.sequence += 1;
  future.stamp_s = 5.0;
  EXPECT_TRUE(w.update(1.0, future).test(Fault::kCameraStampInvalid));
  FrameMeta nan_stamp = camera_frame(100);
  nan_stamp.sequence += 2;
  nan_stamp.stamp_s = std::nan("");
  EXPECT_TRUE(w.update(1.01, nan_stamp).test(Fault::kCameraStampInvalid));
  FrameMeta back = camera_frame(10);
  EXPECT_TRUE(w.update(1.02, back).test(Fault::kCameraStampInvalid));
  // None of them refreshed the stale timer: the last good frame is from t = 0.95 s.
  EXPECT_TRUE(w.update(1.25, back).test(Fault::kCameraStale));
  w.reset();
  EXPECT_TRUE(w.update(0.0, FrameMeta{}).test(Fault::kCameraStale));
}

TEST(SupCameraWatchdog, SequenceZeroAfterFramesIsNoNewFrameAndTurnsStale) {
  CameraWatchdog w(CameraWatchdogLimits{});
  ASSERT_FALSE(run(w, 0, 100, [](int k) { return camera_frame(k); }).any());
  // The camera layer reports "no frame" (sequence 0): nothing resets, nothing refreshes.
  const FaultSet soon = run(w, 100, 10, [](int) { return FrameMeta{}; });
  EXPECT_FALSE(soon.any()) << "the last frame (stamp 0.95 s) is 0.15 s old";
  const FaultSet later = run(w, 110, 20, [](int) { return FrameMeta{}; });
  EXPECT_TRUE(later.test(Fault::kCameraStale));
  EXPECT_FALSE(later.test(Fault::kCameraStampInvalid));
  EXPECT_FALSE(run(w, 130, 40, [](int k) { return camera_frame(k); }).test(Fault::kCameraStale))
      << "frames again: fresh";
}

TEST(SupCameraWatchdog, SequenceWrapAroundIsAcceptedAStepBackIsNot) {
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
  CameraWatchdog w(CameraWatchdogLimits{});
  // Frames max - 3 ... max, then 1, 2, ... (0 is reserved for "no frame").
  FaultSet f;
  for (int k = 0; k < 100; ++k) {
    FrameMeta fm = camera_frame(k);
    const auto n = static_cast<std::uint64_t>(k / test::kCameraPeriodTicks);
    fm.sequence = n < 4 ? max - 3 + n : n - 3;
    f |= w.update(k * kTick_s, fm);
  }
  EXPECT_FALSE(f.any()) << "wrap-around: " << f.names();

  CameraWatchdog back(CameraWatchdogLimits{});
  run(back, 0, 50, [](int k) { return camera_frame(k); });  // sequences 1..10
  FrameMeta step_back = camera_frame(50);
  step_back.sequence = 3;
  EXPECT_TRUE(back.update(50 * kTick_s, step_back).test(Fault::kCameraStampInvalid));
}

}  // namespace
}  // namespace sp::sup
