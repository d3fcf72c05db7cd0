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
  return "";
}

double follow_lane_curvature_1pm(const MapView& map, const Localization& loc, double lookahead_m) {
  // The car's pose from the lane frame at s, then the lookahead point in the car's frame.
  const Pose2 lane = map.lane_centre(loc.s_m);
  const double nx = -std::sin(lane.yaw_rad), ny = std::cos(lane.yaw_rad);
  const double cx = lane.x_m + loc.lateral_m * nx, cy = lane.y_m + loc.lateral_m * ny;
  const double yaw = lane.yaw_rad + loc.heading_error_rad;
  const Pose2 target = map.lane_centre(loc.s_m + lookahead_m);
  const double dx = target.x_m - cx, dy = target.y_m - cy;
  const double x = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double y = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  return 2.0 * y / std::max(x * x + y * y, 1e-6);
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
  return out;
}

}  // namespace sp::rt
