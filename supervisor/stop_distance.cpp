#include "supervisor/stop_distance.h"

#include <cmath>
#include <limits>

namespace sp::sup {

double required_stop_distance_m(double speed_mps, const StopDistanceParams& p) {
  const double v = std::max(0.0, speed_mps);
  return v * p.t_react_s + v * v / (2.0 * p.a_brake_mps2) + p.margin_m;
}

double cap_stop_distance_m(double speed_mps, const StopDistanceParams& p) {
  const double v = std::isfinite(speed_mps) ? std::max(0.0, speed_mps) : 0.0;
  return v * p.cap_react_s + v * v / (2.0 * p.cap_decel_mps2) + p.margin_m;
}

namespace {
// Largest v with v t + v^2 / (2 a) + margin <= d.
double max_speed_within(double distance_m, double a, double t, double margin_m) {
  if (std::isnan(distance_m)) return 0.0;
  if (std::isinf(distance_m) && distance_m > 0.0) return std::numeric_limits<double>::infinity();
  const double free_m = distance_m - margin_m;
  if (free_m <= 0.0) return 0.0;
  // Positive root of v^2/(2a) + v*t - free = 0.
  return a * (std::sqrt(t * t + 2.0 * free_m / a) - t);
}
}  // namespace

double max_speed_to_stop_within_mps(double distance_m, const StopDistanceParams& p) {
  return max_speed_within(distance_m, p.a_brake_mps2, p.t_react_s, p.margin_m);
}

double stop_cap_speed_mps(double distance_m, const StopDistanceParams& p) {
  return max_speed_within(distance_m, p.cap_decel_mps2, p.cap_react_s, p.margin_m);
}

double stop_cap_accel_bound_mps2(double speed_mps, double distance_m, const StopDistanceParams& p) {
  if (std::isinf(distance_m) && distance_m > 0.0) return std::numeric_limits<double>::infinity();
  const double d = std::isnan(distance_m) || distance_m < 0.0 ? 0.0 : distance_m;
  const double v = std::isfinite(speed_mps) ? std::max(0.0, speed_mps) : 0.0;
  const double h = d - cap_stop_distance_m(v, p);
  return (-v + p.cap_recovery_rate_1ps * h) / (p.cap_react_s + v / p.cap_decel_mps2);
}

StopDistanceCheck check_stop_distance(double speed_mps, double obstacle_distance_m,
                                      const StopDistanceParams& p) {
  StopDistanceCheck c;
  const bool unknown = std::isnan(obstacle_distance_m) || obstacle_distance_m < 0.0;
  c.distance_m = unknown ? 0.0 : obstacle_distance_m;
  c.required_m = required_stop_distance_m(speed_mps, p);
  c.speed_cap_mps = stop_cap_speed_mps(c.distance_m, p);
  c.inside = c.distance_m < c.required_m;
  return c;
}

}  // namespace sp::sup
