// What the map tells the supervisor and the lateral fallback at the localised pose: the zone's
// speed limit, the binding curve ahead (sup::binding_curvature_ahead over the preview), the
// drivable corridor in the vehicle frame (the lane centre from just behind the car to the
// horizon, < 1 m apart, and the lane's half width plus a margin: the swept-path guard's corridor),
// and the curvature a pure-pursuit follower of the lane centre asks for (the map-path fallback
// that steers while a perception fault counts down to the minimal-risk stop).
//
// Contract: pure. Without a map or a valid localisation every field is "unknown": no zone cap,
// no curve ahead, no corridor (valid == false) and a NaN map-follow curvature (the control core
// then holds the network's).
#pragma once

#include <limits>

#include "runtime/map_view.h"
#include "runtime/vehicle_port.h"
#include "supervisor/limits.h"
#include "supervisor/path_guard.h"

namespace sp::rt {

struct MapInputsConfig {
  double preview_min_m = 6.0;    ///< curvature preview ahead of the car, at least this
  double preview_time_s = 3.0;   ///< ... and this many seconds at the current speed
  double preview_step_m = 0.5;   ///< sampling of the preview
  double follow_lookahead_min_m = 6.0;  ///< pure-pursuit lookahead of the map follower ...
  double follow_lookahead_s = 1.5;      ///< ... or this many seconds ahead, if farther
  double corridor_margin_m = 0.5;       ///< drivable half width = lane half width + this
  double corridor_behind_m = 2.0;       ///< the corridor starts this far behind the car
  /// Step of the corridor's points along the driven lane (measured on the lane, so a shifted
  /// lane is not spaced wider; 0.75 m: 47 m of corridor in 64 points).
  double corridor_step_m = 0.75;

  /// "" when usable, else the first problem naming the field.
  [[nodiscard]] std::string validate() const;
};

struct MapInputs {
  double zone_speed_cap_mps = sup::kNoZoneCap_mps;
  double path_curvature_1pm = 0.0;
  double path_curvature_distance_m = 0.0;
  double map_follow_curvature_1pm = std::numeric_limits<double>::quiet_NaN();
  sup::LaneCorridor corridor;  ///< valid == false without map or localisation
};

[[nodiscard]] MapInputs map_inputs(const MapView* map, const Localization& loc, double speed_mps,
                                   const MapInputsConfig& config, const sup::SpeedLimits& limits);

/// The lane centre from behind_m behind the localised pose, step_m apart in arc length
/// (kMaxCorridorPoints points), in the car's frame, with the lane's half width plus margin_m.
[[nodiscard]] sup::LaneCorridor lane_corridor(const MapView& map, const Localization& loc, double margin_m,
                                              double behind_m, double step_m);

/// Pure-pursuit curvature towards the lane centre `lookahead_m` ahead of the localised pose.
[[nodiscard]] double follow_lane_curvature_1pm(const MapView& map, const Localization& loc,
                                               double lookahead_m);

}  // namespace sp::rt
