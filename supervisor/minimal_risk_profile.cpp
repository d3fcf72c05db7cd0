#include "supervisor/minimal_risk_profile.h"

#include <algorithm>
#include <cmath>

namespace sp::sup {

MrmProfile mrm_profile(MrmKind kind, const MinimalRiskLimits& limits) {
  return kind == MrmKind::kCritical
             ? MrmProfile{limits.critical_decel_mps2, limits.critical_jerk_mps3}
             : MrmProfile{limits.soft_decel_mps2, limits.soft_jerk_mps3};
}

double next_mrm_accel_mps2(double current_mps2, const MrmProfile& profile, double dt_s) {
  if (!std::isfinite(current_mps2)) return profile.decel_mps2;
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return current_mps2;
  const double step = profile.jerk_mps3 * dt_s;
  return std::clamp(profile.decel_mps2, current_mps2 - step, current_mps2 + step);
}

}  // namespace sp::sup
