// Frame-drop detection on a stream of stamps (pure; no I/O, no clock).
//
// Contract: observe(stamp_s) returns the number of frames estimated missing before this one:
// 0 for a regular interval, round(gap / period) - 1 (at least 1) when the gap exceeds
// gap_factor periods. A stamp that does not increase is counted as non-monotonic and returns 0.
// A non-finite stamp is counted as non-monotonic and ignored.
#pragma once

#include <cstdint>
#include <optional>

namespace sp::io {

struct FrameDropConfig {
  double nominal_period_s = 1.0 / 30.0;
  double gap_factor = 1.5;  ///< gaps above this many periods are drops
  void validate() const;    ///< throws std::invalid_argument
};

class FrameDropDetector {
 public:
  explicit FrameDropDetector(FrameDropConfig config);
  std::uint64_t observe(double stamp_s);

  [[nodiscard]] std::uint64_t drop_events() const { return drop_events_; }
  [[nodiscard]] std::uint64_t frames_missed() const { return frames_missed_; }
  [[nodiscard]] std::uint64_t non_monotonic() const { return non_monotonic_; }
  [[nodiscard]] const FrameDropConfig& config() const { return config_; }

 private:
  FrameDropConfig config_;
  std::optional<double> last_s_;
  std::uint64_t drop_events_ = 0, frames_missed_ = 0, non_monotonic_ = 0;
};

}  // namespace sp::io
