// Lateral actuation limiter: requested path curvature (lateral network or expert) -> the
// curvature actuation may follow, every physics tick. Pure: limits in a struct, state in a
// struct, one free function.
//
// Per tick, in this order:
//   1. guard: non-finite request/speed, or dt_s < 0 / NaN -> hold the last curvature, fault;
//      dt_s == 0 -> hold, no fault.
//   2. bound:  |kappa| <= min(max_curvature_1pm, a_lat_max / max(v, min_speed_mps)^2)
//      (lateral acceleration v^2 * kappa stays below a_lat_max; the low-speed floor keeps the
//      bound finite at standstill, where the geometric steering limit takes over).
//   3. rate:   |kappa - kappa_last| <= max_rate_1pmps * dt_s.
// The output therefore always satisfies the rate limit; it satisfies the bound too, except
// while the rate limit is still unwinding a curvature the bound has just tightened on (speed
// rose faster than the wheel could straighten), which it then approaches at the full rate.
#pragma once

#include <string>

namespace sp::ctl {

struct CurvatureLimits {
  double max_curvature_1pm = 0.25;      ///< geometric: tan(0.6 rad) / 2.6 m wheelbase ~ 0.263
  double max_rate_1pmps = 0.25;         ///< steer rate 0.7 rad/s / 2.6 m ~ 0.27 1/m/s
  double max_lateral_accel_mps2 = 3.0;  ///< comfort bound (ISO 11270 LKA: 3 m/s^2)
  double min_speed_mps = 2.0;           ///< low-speed floor for the lateral-accel bound

  [[nodiscard]] std::string validate() const;
};

struct CurvatureLimiterState {
  double curvature_1pm = 0.0;  ///< last commanded curvature
};

struct CurvatureOutput {
  double curvature_1pm = 0.0;
  bool fault = false;          ///< bad input this tick; last curvature held
  bool bound_limited = false;  ///< the lateral-accel / geometric bound clipped the request
  bool rate_limited = false;   ///< the rate limit clipped the request
};

/// Speed-dependent curvature bound (1/m), >= 0.
[[nodiscard]] double curvature_bound_1pm(const CurvatureLimits& limits, double speed_mps);

CurvatureOutput limit_curvature(const CurvatureLimits& limits, CurvatureLimiterState& state,
                                double requested_1pm, double speed_mps, double dt_s);

/// Kinematic bicycle: road-wheel angle (rad) that yields `curvature_1pm` for `wheelbase_m`.
[[nodiscard]] double steer_angle_for_curvature_rad(double curvature_1pm, double wheelbase_m);

}  // namespace sp::ctl
