#include "vehicle_io/camera/frame_drop_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sp::io {

void FrameDropConfig::validate() const {
  if (!std::isfinite(nominal_period_s) || nominal_period_s <= 0.0) {
    throw std::invalid_argument("FrameDropConfig.nominal_period_s must be > 0 (is the fps known?)");
  }
  if (!std::isfinite(gap_factor) || gap_factor <= 1.0) {
    throw std::invalid_argument("FrameDropConfig.gap_factor must be > 1");
  }
}

FrameDropDetector::FrameDropDetector(FrameDropConfig config) : config_(config) {
  config_.validate();
}

std::uint64_t FrameDropDetector::observe(double stamp_s) {
  if (!std::isfinite(stamp_s) || (last_s_ && stamp_s <= *last_s_)) {
    ++non_monotonic_;
    return 0;
  }
  std::uint64_t missed = 0;
  if (last_s_) {
    const double periods = (stamp_s - *last_s_) / config_.nominal_period_s;
    if (periods > config_.gap_factor) {
      missed = static_cast<std::uint64_t>(std::max(1.0, std::round(periods) - 1.0));
      ++drop_events_;
      frames_missed_ += missed;
    }
  }
  last_s_ = stamp_s;
  return missed;
}

}  // namespace sp::io
