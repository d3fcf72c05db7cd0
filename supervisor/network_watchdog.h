// Network-output watchdog: the speed and lateral networks' latest outputs must be finite, in
// range and fresh. The supervisor trusts neither network; this check is stateless.
//
// Contract: pure function of (t_s, outputs, limits). A stamp that is non-finite or in the
// future beyond tolerance counts as late (its age cannot be trusted).
#pragma once

#include "supervisor/faults.h"
#include "supervisor/limits.h"

namespace sp::sup {

struct NetworkOutputs {
  double target_speed_mps = 0.0;   ///< SpeedNet output
  double speed_stamp_s = 0.0;      ///< stamp of the frame it was computed from
  double curvature_1pm = 0.0;      ///< LateralNet output
  double curvature_stamp_s = 0.0;
};

/// Faults: kSpeedNet{NonFinite,OutOfRange,Late}, kLateralNet{NonFinite,OutOfRange,Late}.
[[nodiscard]] FaultSet check_network_outputs(double t_s, const NetworkOutputs& out,
                                             const NetworkWatchdogLimits& limits);

}  // namespace sp::sup
