// Frames from a live camera (V4L2 through OpenCV's VideoCapture with CAP_V4L2).
//
// Stamps: kDriver takes the driver's buffer time (CAP_PROP_POS_MSEC, monotonic on V4L2);
// kClock reads the Clock given at construction when the frame is grabbed (the app's injected
// clock, so the rest of the tick sees one time base). Frame drops are detected on those stamps
// against the nominal period (requested fps, else the device's). The constructor opens the
// device and throws std::runtime_error naming it when it cannot; next() never throws and
// returns nullopt when a grab fails (counted in read_failures).
#pragma once

#include <string>

#include <opencv2/videoio.hpp>

#include "vehicle_io/camera/frame_drop_detector.h"
#include "vehicle_io/camera/frame_source.h"
#include "common/clock.h"

namespace sp::io {

enum class StampSource { kDriver, kClock };

struct DeviceConfig {
  std::string device = "/dev/video0";  ///< a path, or a number ("0") for the index
  int width = 320;                     ///< requested capture size; frames are resized to it
  int height = 240;
  double fps = 30.0;  ///< requested; 0 = use what the device reports
  StampSource stamps = StampSource::kDriver;
  void validate() const;  ///< throws std::invalid_argument
};

class DeviceSource final : public FrameSource {
 public:
  /// `clock` is required for StampSource::kClock and must outlive the source.
  explicit DeviceSource(DeviceConfig config, const sp::Clock* clock = nullptr);
  [[nodiscard]] std::optional<Frame> next() override;
  [[nodiscard]] FrameSourceStats stats() const override;

 private:
  DeviceConfig config_;
  const sp::Clock* clock_;
  cv::VideoCapture capture_;
  FrameDropDetector drops_{FrameDropConfig{}};
  std::uint64_t seq_ = 0;
  std::uint64_t read_failures_ = 0;
};

}  // namespace sp::io
