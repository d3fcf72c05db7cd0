#include "runtime/map_inputs.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "supervisor/speed_caps.h"

namespace sp::rt {

std::string MapInputsConfig::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(preview_min_m)) return "preview_min_m must be > 0";
  if (!(std::isfinite(preview_time_s) && preview_time_s >= 0.0)) return "preview_time_s must be >= 0";
  if (!positive(preview_step_m)) return "preview_step_m must be > 0";
  if (!positive(follow_lookahead_min_m)) return "follow_lookahead_min_m must be > 0";
  if (!(std::isfinite(follow_lookahead_s) && follow_lookahead_s >= 0.0))
    return "follow_lookahead_s must be >= 0";
  if (!(std::isfinite(corridor_margin_m) && corridor_margin_m >= 0.0)) return "corridor_margin_m must be >= 0";
  if (!(std::isfinite(corridor_behind_m) && corridor_behind_m >= 0.0 && corridor_behind_m < 10.0))
    return "corridor_behind_m must be in [0, 10)";
  if (!(std::isfinite(corridor_step_m) && corridor_step_m > 0.1 && corridor_step_m <= 1.0))
    return "corridor_step_m must be in (0.1, 1]";
  return "";
}

namespace {

/// Map points in the frame of the car localised at `loc`.
class CarFrame {
 public:
  CarFrame(const MapView& map, const Localization& loc) {
    const Pose2 lane = map.lane_centre(loc.s_m);
    x_ = lane.x_m - loc.lateral_m * std::sin(lane.yaw_rad);
    y_ = lane.y_m + loc.lateral_m * std::cos(lane.yaw_rad);
    const double yaw = lane.yaw_rad + loc.heading_error_rad;
    c_ = std::cos(yaw);
    s_ = std::sin(yaw);
  }
  [[nodiscard]] sup::Point2 of(const Pose2& p) const {
    const double dx = p.x_m - x_, dy = p.y_m - y_;
    return {c_ * dx + s_ * dy, -s_ * dx + c_ * dy};
  }

 private:
  double x_ = 0, y_ = 0, c_ = 1, s_ = 0;
};

}  // namespace

double follow_lane_curvature_1pm(const MapView& map, const Localization& loc, double lookahead_m) {
  const sup::Point2 p = CarFrame(map, loc).of(map.lane_centre(loc.s_m + lookahead_m));
  return 2.0 * p.y_m / std::max(p.x_m * p.x_m + p.y_m * p.y_m, 1e-6);
}

sup::LaneCorridor lane_corridor(const MapView& map, const Localization& loc, double margin_m, double behind_m,
                                double step_m) {
  sup::LaneCorridor c;
  c.valid = true;
  c.stamp_s = loc.stamp_s;
  c.half_width_m = map.lane_half_width_m(loc.s_m) + margin_m;
  const CarFrame frame(map, loc);
  c.count = sup::kMaxCorridorPoints;
  // The points step `step_m` along the driven lane, not along the map's s: where the lane is
  // shifted (a chicane's taper, a lane offset in a turn) it is longer than the centreline, and
  // equal steps in s would space the points up to 1.5x farther apart (past the guard's 1.05 m
  // on a 4.5 m shift over an 8 m taper: the corridor was refused as malformed).
  double s = loc.s_m - behind_m;
  sup::Point2 prev = frame.of(map.lane_centre(s));
  c.centreline[0] = prev;
  for (int i = 1; i < c.count; ++i) {
    double ds = step_m;
    sup::Point2 p = frame.of(map.lane_centre(s + ds));
    // Secant iteration on the chord length; the lane's stretch varies slowly over one step,
    // so two or three rounds bring the chord within 1 % of the step.
    for (int k = 0; k < 4; ++k) {
      const double chord = std::hypot(p.x_m - prev.x_m, p.y_m - prev.y_m);
      if (!(chord > 0.0) || std::abs(chord - step_m) <= 0.01 * step_m) break;
      ds *= step_m / chord;
      p = frame.of(map.lane_centre(s + ds));
    }
    s += ds;
    c.centreline[static_cast<std::size_t>(i)] = p;
    prev = p;
  }
  return c;
}

MapInputs map_inputs(const MapView* map, const Localization& loc, double speed_mps,
                     const MapInputsConfig& c, const sup::SpeedLimits& limits) {
  MapInputs out;
  if (map == nullptr || !loc.valid || !std::isfinite(loc.s_m) || !std::isfinite(loc.lateral_m) ||
      !std::isfinite(loc.heading_error_rad))
    return out;
  const double v = std::isfinite(speed_mps) ? std::max(0.0, speed_mps) : 0.0;
  out.zone_speed_cap_mps = map->speed_limit_mps(loc.s_m);
  const double preview_m = std::max(c.preview_min_m, v * c.preview_time_s);
  const sup::CurvaturePreview curve = sup::binding_curvature_ahead(
      [&](double d) { return map->lane_curvature_1pm(loc.s_m + d); }, preview_m, c.preview_step_m, limits);
  out.path_curvature_1pm = curve.curvature_1pm;
  out.path_curvature_distance_m = curve.distance_m;
  out.map_follow_curvature_1pm =
      follow_lane_curvature_1pm(*map, loc, std::max(c.follow_lookahead_min_m, v * c.follow_lookahead_s));
  out.corridor = lane_corridor(*map, loc, c.corridor_margin_m, c.corridor_behind_m, c.corridor_step_m);
  return out;
}

}  // namespace sp::rt
