// Minimal-risk stop profile: the forced acceleration moves toward the profile's deceleration
// at no more than its jerk bound, then holds it until standstill.
//
// Contract: pure. |next - current| <= jerk * dt, and next never leaves [min(current, target),
// max(current, target)], so the profile is jerk-bounded from wherever it starts (e.g. back up
// from an emergency brake) and never overshoots. dt <= 0 or non-finite holds the current value.
#pragma once

#include "supervisor/limits.h"

namespace sp::sup {

enum class MrmKind { kSoft, kCritical };

struct MrmProfile {
  double decel_mps2 = 0.0;  ///< < 0
  double jerk_mps3 = 0.0;   ///< > 0
};

[[nodiscard]] MrmProfile mrm_profile(MrmKind kind, const MinimalRiskLimits& limits);

[[nodiscard]] double next_mrm_accel_mps2(double current_mps2, const MrmProfile& profile,
                                         double dt_s);

}  // namespace sp::sup
