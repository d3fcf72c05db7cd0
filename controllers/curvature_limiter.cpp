#include "controllers/curvature_limiter.h"

#include <algorithm>
#include <cmath>

namespace sp::ctl {

std::string CurvatureLimits::validate() const {
  if (!std::isfinite(max_curvature_1pm) || !(max_curvature_1pm > 0))
    return "max_curvature_1pm must be > 0";
  if (!std::isfinite(max_rate_1pmps) || !(max_rate_1pmps > 0)) return "max_rate_1pmps must be > 0";
  if (!std::isfinite(max_lateral_accel_mps2) || !(max_lateral_accel_mps2 > 0))
    return "max_lateral_accel_mps2 must be > 0";
  if (!std::isfinite(min_speed_mps) || !(min_speed_mps > 0)) return "min_speed_mps must be > 0";
  return {};
}

double curvature_bound_1pm(const CurvatureLimits& limits, double speed_mps) {
  const double v = std::max(std::abs(speed_mps), limits.min_speed_mps);
  return std::min(limits.max_curvature_1pm, limits.max_lateral_accel_mps2 / (v * v));
}

CurvatureOutput limit_curvature(const CurvatureLimits& limits, CurvatureLimiterState& state,
                                double requested_1pm, double speed_mps, double dt_s) {
  CurvatureOutput out;
  out.curvature_1pm = state.curvature_1pm;
  if (std::isnan(dt_s) || dt_s < 0 || !std::isfinite(dt_s) || !std::isfinite(requested_1pm) ||
      !std::isfinite(speed_mps)) {
    out.fault = true;
    return out;
  }
  if (dt_s == 0) return out;

  const double bound = curvature_bound_1pm(limits, speed_mps);
  const double bounded = std::clamp(requested_1pm, -bound, bound);
  out.bound_limited = bounded != requested_1pm;

  const double step = limits.max_rate_1pmps * dt_s;
  const double next = std::clamp(bounded, state.curvature_1pm - step, state.curvature_1pm + step);
  out.rate_limited = next != bounded;

  state.curvature_1pm = next;
  out.curvature_1pm = next;
  return out;
}

double steer_angle_for_curvature_rad(double curvature_1pm, double wheelbase_m) {
  return std::atan(wheelbase_m * curvature_1pm);
}

}  // namespace sp::ctl
