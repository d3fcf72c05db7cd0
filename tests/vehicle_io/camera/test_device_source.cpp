// DeviceSource: configuration errors name the device; a real capture runs only where
// /dev/video0 exists (skipped otherwise, e.g. in CI).
#include <gtest/gtest.h>

#include <filesystem>

#include "vehicle_io/camera/device_source.h"

namespace sp::io {
namespace {

TEST(CameraDevice, MissingDeviceIsAConfigurationError) {
  DeviceConfig c;
  c.device = "/dev/video_speedpilot_none";
  try {
    DeviceSource src(c);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/video_speedpilot_none"), std::string::npos)
        << e.what();
  }
}

TEST(CameraDevice, RejectsBadConfig) {
  DeviceConfig c;
  c.width = 0;
  EXPECT_THROW(DeviceSource{c}, std::invalid_argument);
  DeviceConfig needs_clock;
  needs_clock.stamps = StampSource::kClock;
  EXPECT_THROW(DeviceSource{needs_clock}, std::invalid_argument);
}

TEST(CameraDevice, CapturesFromVideo0WithClockStamps) {
  if (!std::filesystem::exists("/dev/video0")) GTEST_SKIP() << "/dev/video0 not present";
  sp::SimClock clock;
  DeviceConfig c;
  c.stamps = StampSource::kClock;
  DeviceSource src(c, &clock);
  for (int i = 0; i < 3; ++i) {
    clock.advance_s(1.0 / 30.0);
    const auto f = src.next();
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->bgr.size(), cv::Size(320, 240));
    EXPECT_DOUBLE_EQ(f->stamp_s, clock.now_s());
  }
}

}  // namespace
}  // namespace sp::io
