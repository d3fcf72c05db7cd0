// The two learned decisions of one control tick, behind small interfaces, so the stack runs the
// same with the networks (net_policy.h) or with the privileged oracle (oracle_policy.h).
//
// Contract: called at the camera rate with the newest frame (BGR, 8-bit) and its context; the
// stack holds the latest output (with the frame's stamp) between frames. An implementation may
// return a non-finite or out-of-range value: the supervisor's network watchdog turns that into a
// fault, so implementations never throw from target_speed_mps()/curvature_1pm(). reset() is
// called at episode start (streaming LSTM state, reaction buffers). Not thread-safe.
#pragma once

#include <opencv2/core.hpp>

#include <optional>

#include "common/vehicle_state.h"
#include "track_sim/sim_session.h"

namespace sp::app {

struct PolicyContext {
  double t_s = 0.0;           ///< stamp of the frame (injected clock)
  double dt_s = 0.05;         ///< time since the previous policy call (camera period)
  VehicleState vehicle;       ///< measured state, as a real car would report it
  /// Privileged simulator ground truth. Only the oracle reads it; a network policy must not
  /// (and on a real car it is empty).
  std::optional<sim::GroundTruth> truth;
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

}  // namespace sp::app
