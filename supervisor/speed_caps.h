// Speed caps: global, per track zone, and from the curvature ahead (v <= sqrt(a_lat_max/|k|)),
// combined with the stop-distance cap into one effective cap and the name of the binding one.
//
// Contract: pure functions. Non-finite or negative zone caps / curvatures are the caller's to
// flag as faults; here they resolve to the most restrictive value (cap 0), never to "no cap".
// +infinity zone cap means "no zone limit".
#pragma once

#include <string_view>

#include "supervisor/limits.h"

namespace sp::sup {

enum class CapSource { kGlobal, kZone, kCurvature, kStopDistance };

[[nodiscard]] std::string_view cap_source_name(CapSource s);

/// v such that v^2 * |kappa| = a_lat_max; +inf on a straight (|kappa| < min_curvature_1pm).
[[nodiscard]] double curvature_speed_cap_mps(double curvature_1pm, const SpeedLimits& limits);

/// The zone cap as given, 0 when NaN or negative.
[[nodiscard]] double zone_speed_cap_mps(double zone_cap_mps);

struct SpeedCaps {
  double global_mps = 0.0;
  double zone_mps = 0.0;
  double curvature_mps = 0.0;
  double stop_distance_mps = 0.0;
  double effective_mps = 0.0;        ///< min of the four, always finite and >= 0
  CapSource binding = CapSource::kGlobal;
};

[[nodiscard]] SpeedCaps combine_speed_caps(const SpeedLimits& limits, double zone_cap_mps,
                                           double path_curvature_1pm, double stop_cap_mps);

/// True when the speed is above the cap by more than the tolerance (no positive accel then).
[[nodiscard]] bool over_cap(double speed_mps, double cap_mps, const SpeedLimits& limits);

}  // namespace sp::sup
