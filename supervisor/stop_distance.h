// RSS-style stop distance (Shalev-Shwartz et al. 2017, longitudinal safe distance with a
// static obstacle): the car must be able to stop before the nearest obstacle in its path.
//
//   required(v) = v * t_react + v^2 / (2 * a_brake) + margin
//   cap(d)      = largest v with required(v) <= d  (0 when d <= margin)
//
// Contract: pure functions of (speed, distance, params). A non-finite or negative distance
// means "unknown": it is treated as an obstacle at 0 m (deny by default); +inf means no
// obstacle. inside == true means the car can no longer stop with a_brake before the obstacle:
// the supervisor brakes at the emergency limit and never commands positive acceleration.
#pragma once

#include "supervisor/limits.h"

namespace sp::sup {

[[nodiscard]] double required_stop_distance_m(double speed_mps, const StopDistanceParams& p);

/// Largest speed that can still stop within distance_m (inverse of required_stop_distance_m).
[[nodiscard]] double max_speed_to_stop_within_mps(double distance_m, const StopDistanceParams& p);

/// The stop-distance speed cap: the same inverse with the cap's gentler cap_react_s and
/// cap_decel_mps2, so it is always below max_speed_to_stop_within_mps.
[[nodiscard]] double stop_cap_speed_mps(double distance_m, const StopDistanceParams& p);

/// Inverse of stop_cap_speed_mps: v * cap_react_s + v^2 / (2 * cap_decel_mps2) + margin, the
/// distance the cap plans to stop from v (the swept-path guard's preview horizon).
[[nodiscard]] double cap_stop_distance_m(double speed_mps, const StopDistanceParams& p);

/// The stop cap as a control barrier function (Ames et al., "Control Barrier Function Based
/// Quadratic Programs for Safety Critical Systems", IEEE TAC 2017, whose example is adaptive
/// cruise): h(v, d) = d - cap_stop_distance_m(v) >= 0 is the set under the cap, and with
/// d' = -v, v' = a its derivative is h' = -v - (cap_react + v / cap_decel) a. The largest a with
/// h' >= -cap_recovery_rate * h:
///
///   a_max(v, d) = (-v + cap_recovery_rate * h) / (cap_react + v / cap_decel)
///
/// At h = 0 it is the deceleration the cap itself falls at under the car; above the cap (h < 0)
/// it brakes harder so that h returns to 0 (at the rate); well under the cap it is a large
/// positive number. Continuous in v and d. +inf distance: +inf; unknown (NaN, < 0): as 0 m.
[[nodiscard]] double stop_cap_accel_bound_mps2(double speed_mps, double distance_m,
                                               const StopDistanceParams& p);

struct StopDistanceCheck {
  double distance_m = 0.0;          ///< obstacle distance as used (unknown -> 0)
  double required_m = 0.0;          ///< required(v) at the current speed
  double speed_cap_mps = 0.0;       ///< stop_cap_speed_mps(distance)
  bool inside = false;              ///< distance < required(v): emergency brake
};

[[nodiscard]] StopDistanceCheck check_stop_distance(double speed_mps, double obstacle_distance_m,
                                                    const StopDistanceParams& p);

}  // namespace sp::sup
