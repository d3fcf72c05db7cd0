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
  }
  return "unknown";
}

double curvature_speed_cap_mps(double curvature_1pm, const SpeedLimits& limits) {
  if (std::isnan(curvature_1pm)) return 0.0;
  const double k = std::abs(curvature_1pm);
  if (k < limits.min_curvature_1pm) return std::numeric_limits<double>::infinity();
  return std::sqrt(limits.a_lat_max_mps2 / k);  // k = inf gives 0
}

double zone_speed_cap_mps(double zone_cap_mps) {
  if (std::isnan(zone_cap_mps) || zone_cap_mps < 0.0) return 0.0;
  return zone_cap_mps;
}

SpeedCaps combine_speed_caps(const SpeedLimits& limits, double zone_cap_mps,
                             double path_curvature_1pm, double stop_cap_mps) {
  SpeedCaps c;
  c.global_mps = limits.global_cap_mps;
  c.zone_mps = zone_speed_cap_mps(zone_cap_mps);
  c.curvature_mps = curvature_speed_cap_mps(path_curvature_1pm, limits);
  c.stop_distance_mps = std::isnan(stop_cap_mps) ? 0.0 : std::max(0.0, stop_cap_mps);

  // Ordered so that ties name the most specific reason last-wins: global, zone, curve, stop.
  const std::pair<double, CapSource> rows[] = {
      {c.global_mps, CapSource::kGlobal},
      {c.zone_mps, CapSource::kZone},
      {c.curvature_mps, CapSource::kCurvature},
      {c.stop_distance_mps, CapSource::kStopDistance},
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
