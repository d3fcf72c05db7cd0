// Camera-frame watchdog: stale frame (stamp age), frozen frame (identical content hash on
// consecutive new frames), frame-rate drop (filtered inter-frame interval) and invalid stamps.
//
// Contract: update() once per supervisor tick with the metadata of the newest frame the
// camera layer holds. A frame is "new" when its sequence number changed. sequence == 0 means
// no frame (reported stale once the last frame ages; it does not reset anything). Sequence
// numbers compare in serial-number order (RFC 1982): after UINT64_MAX comes 1 (wrap-around,
// accepted); any other step back is an invalid stamp. A single dropped frame is tolerated (the rate filter absorbs
// it); a sustained drop to 50% rate, a freeze or a stall is a fault. Time comes from t_s only.
#pragma once

#include <cstdint>

#include "supervisor/faults.h"
#include "supervisor/limits.h"

namespace sp::sup {

struct FrameMeta {
  std::uint64_t sequence = 0;      ///< increments per captured frame; 0 = none yet
  double stamp_s = 0.0;            ///< capture time, same clock as SupervisorInput::t_s
  std::uint64_t content_hash = 0;  ///< hash of the pixels (any stable 64-bit hash)
};

class CameraWatchdog {
 public:
  explicit CameraWatchdog(const CameraWatchdogLimits& limits) : limits_(limits) { reset(); }

  /// Faults: kCameraStale, kCameraFrozen, kCameraRateLow, kCameraStampInvalid.
  FaultSet update(double t_s, const FrameMeta& frame);

  [[nodiscard]] double filtered_rate_hz() const { return 1.0 / interval_ema_s_; }
  void reset();

 private:
  CameraWatchdogLimits limits_;
  bool have_frame_ = false;
  std::uint64_t last_sequence_ = 0;
  std::uint64_t last_hash_ = 0;
  double last_stamp_s_ = 0.0;
  std::int32_t identical_frames_ = 0;  ///< new frames in a row whose hash equals the previous
  double interval_ema_s_ = 0.0;
};

}  // namespace sp::sup
