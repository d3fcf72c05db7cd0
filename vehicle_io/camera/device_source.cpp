#include "vehicle_io/camera/device_source.h"

#include <cmath>
#include <stdexcept>

#include "vehicle_io/camera/video_file_source.h"

namespace sp::io {

void DeviceConfig::validate() const {
  if (device.empty()) throw std::invalid_argument("DeviceConfig.device is empty");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("DeviceConfig.width/height must be > 0");
  if (!std::isfinite(fps) || fps < 0.0)
    throw std::invalid_argument("DeviceConfig.fps must be >= 0");
}

DeviceSource::DeviceSource(DeviceConfig config, const sp::Clock* clock)
    : config_(std::move(config)), clock_(clock) {
  config_.validate();
  if (config_.stamps == StampSource::kClock && clock_ == nullptr) {
    throw std::invalid_argument("DeviceSource: StampSource::kClock needs a clock");
  }
  const bool is_index = config_.device.find_first_not_of("0123456789") == std::string::npos;
  const bool opened = is_index ? capture_.open(std::stoi(config_.device), cv::CAP_V4L2)
                               : capture_.open(config_.device, cv::CAP_V4L2);
  if (!opened || !capture_.isOpened()) {
    throw std::runtime_error("camera " + config_.device +
                             ": cannot open with V4L2 (missing, busy or no permission)");
  }
  capture_.set(cv::CAP_PROP_FRAME_WIDTH, config_.width);
  capture_.set(cv::CAP_PROP_FRAME_HEIGHT, config_.height);
  if (config_.fps > 0.0) capture_.set(cv::CAP_PROP_FPS, config_.fps);
  const double fps = config_.fps > 0.0 ? config_.fps : capture_.get(cv::CAP_PROP_FPS);
  if (!std::isfinite(fps) || fps <= 0.0) {
    throw std::runtime_error("camera " + config_.device +
                             ": reports no frame rate; set DeviceConfig.fps");
  }
  drops_ = FrameDropDetector(FrameDropConfig{1.0 / fps, 1.5});
}

std::optional<Frame> DeviceSource::next() {
  cv::Mat raw;
  if (!capture_.read(raw) || raw.empty()) {
    ++read_failures_;
    return std::nullopt;
  }
  Frame f;
  f.bgr = to_bgr(raw, config_.width, config_.height);
  if (f.bgr.type() != CV_8UC3) {
    ++read_failures_;
    return std::nullopt;
  }
  f.stamp_s = config_.stamps == StampSource::kClock ? clock_->now_s()
                                                    : capture_.get(cv::CAP_PROP_POS_MSEC) * 1e-3;
  f.seq = seq_++;
  drops_.observe(f.stamp_s);
  return f;
}

FrameSourceStats DeviceSource::stats() const {
  FrameSourceStats s;
  s.delivered = seq_;
  s.drop_events = drops_.drop_events();
  s.frames_missed = drops_.frames_missed();
  s.non_monotonic = drops_.non_monotonic();
  s.read_failures = read_failures_;
  s.nominal_period_s = drops_.config().nominal_period_s;
  return s;
}

}  // namespace sp::io
