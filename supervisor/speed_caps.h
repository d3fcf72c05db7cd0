// Speed caps: global, per track zone, and from the curvature ahead (v <= sqrt(a_lat_max/|k|)
// in the curve, and the braking curve down to it before: curvature_preview_cap_mps),
// combined with the stop-distance and swept-path caps into one effective cap and the name of the binding one.
//
// Contract: pure functions. Non-finite or negative zone caps / curvatures are the caller's to
// flag as faults; here they resolve to the most restrictive value (cap 0), never to "no cap".
// +infinity zone cap means "no zone limit".
#pragma once

#include <limits>
#include <string_view>

#include "supervisor/limits.h"

namespace sp::sup {

enum class CapSource { kGlobal, kZone, kCurvature, kStopDistance, kSweptPath };

[[nodiscard]] std::string_view cap_source_name(CapSource s);

/// v such that v^2 * |kappa| = a_lat_max; +inf on a straight (|kappa| < min_curvature_1pm).
[[nodiscard]] double curvature_speed_cap_mps(double curvature_1pm, const SpeedLimits& limits);

/// The cap now for a curve `distance_m` ahead: the largest v >= v_curve with
/// v t + (v^2 - v_curve^2) / (2 a) <= max(0, d - margin) (SpeedLimits::curve_preview_*);
/// distance 0 is curvature_speed_cap_mps. A NaN or negative
/// distance counts as 0 (the curve is here), +inf as "no curve".
[[nodiscard]] double curvature_preview_cap_mps(double curvature_1pm, double distance_m, const SpeedLimits& limits);

/// The curve ahead that binds: the sample of kappa_at(d), d = 0, step, ... <= preview_m, with the
/// lowest curvature_preview_cap_mps. What the app hands the supervisor as
/// (path_curvature_1pm, path_curvature_distance_m).
struct CurvaturePreview {
  double curvature_1pm = 0.0;
  double distance_m = 0.0;
};
template <class KappaAt>
[[nodiscard]] CurvaturePreview binding_curvature_ahead(KappaAt kappa_at, double preview_m, double step_m,
                                                       const SpeedLimits& limits) {
  CurvaturePreview best;
  double best_cap = curvature_preview_cap_mps(0.0, 0.0, limits);
  for (double d = 0.0; d <= preview_m; d += step_m) {
    const double k = kappa_at(d);
    const double cap = curvature_preview_cap_mps(k, d, limits);
    if (cap < best_cap) best_cap = cap, best = {k, d};
  }
  return best;
}

/// The zone cap as given, 0 when NaN or negative.
[[nodiscard]] double zone_speed_cap_mps(double zone_cap_mps);

struct SpeedCaps {
  double global_mps = 0.0;
  double zone_mps = 0.0;
  double curvature_mps = 0.0;
  double stop_distance_mps = 0.0;
  double swept_path_mps = 0.0;       ///< swept-path guard: stop short of its first conflict
  double effective_mps = 0.0;        ///< min of the five, always finite and >= 0
  CapSource binding = CapSource::kGlobal;
};

[[nodiscard]] SpeedCaps combine_speed_caps(const SpeedLimits& limits, double zone_cap_mps,
                                           double path_curvature_1pm, double path_curvature_distance_m,
                                           double stop_cap_mps,
                                           double swept_path_cap_mps =
                                               std::numeric_limits<double>::infinity());

/// True when the speed is above the cap by more than the tolerance (no positive accel then).
[[nodiscard]] bool over_cap(double speed_mps, double cap_mps, const SpeedLimits& limits);

}  // namespace sp::sup
