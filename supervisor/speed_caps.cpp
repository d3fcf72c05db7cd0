#include "supervisor/speed_caps.h"

#include <cmath>
#include <limits>

namespace sp::sup {

std::string_view cap_source_name(CapSource s) {
  switch (s) {
    case CapSource::kGlobal: return "global";
    case CapSource::kZone: return "zone";
    case CapSource::kCurvature: return "curvature";
    case CapSource::kStopDistance: return "stop_distance";
    case CapSource::kSweptPath: return "swept_path";
  }
  return "unknown";
}

double curvature_speed_cap_mps(double curvature_1pm, const SpeedLimits& limits) {
  if (std::isnan(curvature_1pm)) return 0.0;
  const double k = std::abs(curvature_1pm);
  if (k < limits.min_curvature_1pm) return std::numeric_limits<double>::infinity();
  return std::sqrt(limits.a_lat_max_mps2 / k);  // k = inf gives 0
}

double curvature_preview_cap_mps(double curvature_1pm, double distance_m, const SpeedLimits& limits) {
  const double v_curve = curvature_speed_cap_mps(curvature_1pm, limits);
  if (!std::isfinite(v_curve)) return v_curve;  // a straight: no cap
  if (std::isnan(distance_m) || distance_m < 0.0) distance_m = 0.0;
  const double room = std::max(0.0, distance_m - limits.curve_preview_margin_m);
  // v t + (v^2 - vc^2) / (2 a) = room  ->  v = -a t + sqrt(a^2 t^2 + vc^2 + 2 a room)
  const double a = limits.curve_preview_decel_mps2, tr = limits.curve_preview_response_s;
  const double v = -a * tr + std::sqrt(a * a * tr * tr + v_curve * v_curve + 2.0 * a * room);
  return std::max(v_curve, v);
}

double zone_speed_cap_mps(double zone_cap_mps) {
  if (std::isnan(zone_cap_mps) || zone_cap_mps < 0.0) return 0.0;
  return zone_cap_mps;
}

SpeedCaps combine_speed_caps(const SpeedLimits& limits, double zone_cap_mps,
                             double path_curvature_1pm, double path_curvature_distance_m,
                             double stop_cap_mps, double swept_path_cap_mps) {
  SpeedCaps c;
  c.global_mps = limits.global_cap_mps;
  c.zone_mps = zone_speed_cap_mps(zone_cap_mps);
  c.curvature_mps = curvature_preview_cap_mps(path_curvature_1pm, path_curvature_distance_m, limits);
  c.stop_distance_mps = std::isnan(stop_cap_mps) ? 0.0 : std::max(0.0, stop_cap_mps);
  c.swept_path_mps = std::isnan(swept_path_cap_mps) ? 0.0 : std::max(0.0, swept_path_cap_mps);

  // Ordered so that ties name the most specific reason last-wins: global, zone, curve, stop,
  // swept path.
  const std::pair<double, CapSource> rows[] = {
      {c.global_mps, CapSource::kGlobal},
      {c.zone_mps, CapSource::kZone},
      {c.curvature_mps, CapSource::kCurvature},
      {c.stop_distance_mps, CapSource::kStopDistance},
      {c.swept_path_mps, CapSource::kSweptPath},
  };
  c.effective_mps = c.global_mps;  // finite by validate(), so the minimum is finite
  for (const auto& [cap, source] : rows) {
    if (cap < c.effective_mps) {
      c.effective_mps = cap;
      c.binding = source;
    }
  }
  return c;
}

bool over_cap(double speed_mps, double cap_mps, const SpeedLimits& limits) {
  return speed_mps > cap_mps + limits.cap_tolerance_mps;
}

}  // namespace sp::sup
