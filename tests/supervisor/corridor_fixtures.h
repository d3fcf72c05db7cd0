// Hand-built lanes and obstacle reports for the swept-path guard's tests (path_guard_test.cpp:
// geometry and inputs; path_guard_supervisor_test.cpp: its wiring in the Supervisor).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>

#include "supervisor/path_guard.h"

namespace sp::sup::test {

/// Straight lane along +x, from x = x0 in 1 m steps (64 points: x0 .. x0 + 63).
inline LaneCorridor straight_corridor(double half_width_m, double x0_m = -3.0, int count = 64,
                               double y_m = 0.0, double t_s = 0.0) {
  LaneCorridor c;
  c.valid = true;
  c.stamp_s = t_s;
  c.half_width_m = half_width_m;
  c.count = count;
  for (int i = 0; i < count; ++i) c.centreline[static_cast<std::size_t>(i)] = {x0_m + i, y_m};
  return c;
}

/// Lane turning left on a circle of radius r tangent to +x at the origin, from s = -3 m to
/// s = 24.9 m (half a turn of the track's 8 m hairpin), 0.9 m apart.
inline LaneCorridor arc_corridor(double radius_m, double half_width_m) {
  LaneCorridor c;
  c.valid = true;
  c.half_width_m = half_width_m;
  c.count = 32;
  for (int i = 0; i < c.count; ++i) {
    const double th = (-3.0 + 0.9 * i) / radius_m;
    c.centreline[static_cast<std::size_t>(i)] = {radius_m * std::sin(th), radius_m * (1.0 - std::cos(th))};
  }
  return c;
}

/// Lane straight along +x up to x = turn_at_m, then turning left on a circle of radius r, from
/// s = -3 m in 0.9 m steps (64 points).
inline LaneCorridor straight_then_arc(double turn_at_m, double radius_m, double half_width_m) {
  LaneCorridor c;
  c.valid = true;
  c.half_width_m = half_width_m;
  c.count = 64;
  for (int i = 0; i < c.count; ++i) {
    const double s = -3.0 + 0.9 * i;
    const double th = std::max(s - turn_at_m, 0.0) / radius_m;
    c.centreline[static_cast<std::size_t>(i)] =
        s <= turn_at_m ? Point2{s, 0.0}
                       : Point2{turn_at_m + radius_m * std::sin(th), radius_m * (1.0 - std::cos(th))};
  }
  return c;
}

inline Point2 on_arc(double k, double s) { return {std::sin(k * s) / k, (1.0 - std::cos(k * s)) / k}; }

inline PerceivedObstacles cones(std::initializer_list<ObstacleReport> items, double t_s = 0.0) {
  PerceivedObstacles o;
  o.valid = true;
  o.stamp_s = t_s;
  for (const ObstacleReport& r : items) o.items[static_cast<std::size_t>(o.count++)] = r;
  return o;
}

}  // namespace sp::sup::test
