// A source of camera frames: the simulator's renderer, a V4L2 device, or a video file.
//
// Contract: next() returns the next frame (BGR, 8-bit, 3 channels) with a stamp in seconds on
// the source's time base and a sequence number that counts every frame the source delivered
// (0, 1, 2, ...), or nullopt at the end of a file or when the device stops delivering. next()
// never throws; open failures are reported by the source's constructor (configuration time).
// stats() reports frame drops: a gap between consecutive stamps larger than 1.5 nominal
// periods counts as one drop event and round(gap / period) - 1 missed frames.
#pragma once

#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

namespace sp::io {

struct Frame {
  cv::Mat bgr;
  double stamp_s = 0.0;
  std::uint64_t seq = 0;
};

struct FrameSourceStats {
  std::uint64_t delivered = 0;
  std::uint64_t drop_events = 0;    ///< gaps longer than 1.5 periods
  std::uint64_t frames_missed = 0;  ///< estimated frames lost in those gaps
  std::uint64_t non_monotonic = 0;  ///< stamps that did not increase
  std::uint64_t read_failures = 0;  ///< frames the back-end could not decode / grab
  double nominal_period_s = 0.0;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  [[nodiscard]] virtual std::optional<Frame> next() = 0;
  [[nodiscard]] virtual FrameSourceStats stats() const = 0;
};

}  // namespace sp::io
