#include "supervisor/camera_watchdog.h"

#include <cmath>

namespace sp::sup {
namespace {

// Serial-number order (RFC 1982): b comes after a when (b - a) mod 2^64 lies in (0, 2^63), so
// the successor of UINT64_MAX (sequence 0 being reserved) is 1, not a step back.
bool sequence_after(std::uint64_t b, std::uint64_t a) {
  const std::uint64_t d = b - a;
  return d != 0 && d < (std::uint64_t{1} << 63);
}

}  // namespace

void CameraWatchdog::reset() {
  have_frame_ = false;
  last_sequence_ = 0;
  last_hash_ = 0;
  last_stamp_s_ = 0.0;
  identical_frames_ = 0;
  interval_ema_s_ = 1.0 / limits_.nominal_rate_hz;
}

FaultSet CameraWatchdog::update(double t_s, const FrameMeta& frame) {
  FaultSet faults;
  const bool stamp_ok =
      std::isfinite(frame.stamp_s) && frame.stamp_s <= t_s + limits_.future_tolerance_s;

  if (frame.sequence != 0 && frame.sequence != last_sequence_) {
    if (!stamp_ok || (have_frame_ && !sequence_after(frame.sequence, last_sequence_))) {
      // Untrustworthy frame: report it and keep the last good frame as reference, so a bad
      // stamp can neither refresh the stale timer nor reset the freeze counter.
      faults.set(Fault::kCameraStampInvalid);
    } else {
      if (have_frame_) {
        const double interval_s = frame.stamp_s - last_stamp_s_;
        if (interval_s > 0.0) {
          interval_ema_s_ += limits_.rate_filter_alpha * (interval_s - interval_ema_s_);
        }
        identical_frames_ = frame.content_hash == last_hash_ ? identical_frames_ + 1 : 0;
      }
      have_frame_ = true;
      last_stamp_s_ = frame.stamp_s;
      last_hash_ = frame.content_hash;
    }
    last_sequence_ = frame.sequence;
  }

  faults.set(Fault::kCameraStale, !have_frame_ || t_s - last_stamp_s_ > limits_.stale_age_s);
  faults.set(Fault::kCameraFrozen, identical_frames_ >= limits_.frozen_repeats);
  faults.set(Fault::kCameraRateLow, interval_ema_s_ > 1.0 / limits_.min_rate_hz);
  return faults;
}

}  // namespace sp::sup
