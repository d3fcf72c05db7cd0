// The two learned decisions of one control tick, behind small interfaces, so the loop runs the
// same with the networks (net_policy.h) or with the privileged oracle (runtime/sim/
// oracle_policy.h, which reads the simulator it is bound to, never anything passed here).
//
// Contract: called at the camera rate with the newest frame (BGR, 8-bit) and its context; the
// loop holds the latest output (with the frame's stamp) between frames. An implementation may
// return a non-finite or out-of-range value: the supervisor's network watchdog turns that into a
// fault, so implementations never throw from target_speed_mps()/curvature_1pm(). reset() is
// called at episode start (streaming LSTM state, reaction buffers). Not thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include "common/vehicle_state.h"

namespace sp::rt {

struct PolicyContext {
  double t_s = 0.0;           ///< stamp of the frame (injected clock)
  double dt_s = 0.05;         ///< time since the previous policy call (camera period)
  VehicleState vehicle;       ///< measured state, as the vehicle reports it
};

class SpeedPolicy {
 public:
  virtual ~SpeedPolicy() = default;
  virtual double target_speed_mps(const cv::Mat& frame, const PolicyContext& ctx) = 0;
  virtual void reset() = 0;
  /// VisualBackProp mask of the last call (CV_32F in [0, 1], frame size) when available.
  [[nodiscard]] virtual cv::Mat explain_mask() const { return {}; }
  [[nodiscard]] virtual const char* name() const = 0;
};

class LateralPolicy {
 public:
  virtual ~LateralPolicy() = default;
  virtual double curvature_1pm(const cv::Mat& frame, const PolicyContext& ctx) = 0;
  virtual void reset() = 0;
  [[nodiscard]] virtual const char* name() const = 0;
};

}  // namespace sp::rt
