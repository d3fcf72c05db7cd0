// What the map tells the supervisor and the lateral fallback at the localised pose: the zone's
// speed limit, the binding curve ahead (sup::binding_curvature_ahead over the preview), and the
// curvature a pure-pursuit follower of the lane centre asks for (the map-path fallback that
// steers while a perception fault counts down to the minimal-risk stop).
//
// Contract: pure. Without a map or a valid localisation every field is "unknown": no zone cap,
// no curve ahead, and a NaN map-follow curvature (the control core then holds the network's).
#pragma once

#include <limits>

#include "runtime/map_view.h"
#include "runtime/vehicle_port.h"
#include "supervisor/limits.h"

namespace sp::rt {

struct MapInputsConfig {
  double preview_min_m = 6.0;    ///< curvature preview ahead of the car, at least this
  double preview_time_s = 3.0;   ///< ... and this many seconds at the current speed
  double preview_step_m = 0.5;   ///< sampling of the preview
  double follow_lookahead_min_m = 4.0;  ///< pure-pursuit lookahead of the map follower ...
  double follow_lookahead_s = 0.8;      ///< ... or this many seconds ahead, if farther

  /// "" when usable, else the first problem naming the field.
  [[nodiscard]] std::string validate() const;
};

struct MapInputs {
  double zone_speed_cap_mps = sup::kNoZoneCap_mps;
  double path_curvature_1pm = 0.0;
  double path_curvature_distance_m = 0.0;
  double map_follow_curvature_1pm = std::numeric_limits<double>::quiet_NaN();
};

[[nodiscard]] MapInputs map_inputs(const MapView* map, const Localization& loc, double speed_mps,
                                   const MapInputsConfig& config, const sup::SpeedLimits& limits);

/// Pure-pursuit curvature towards the lane centre `lookahead_m` ahead of the localised pose.
[[nodiscard]] double follow_lane_curvature_1pm(const MapView& map, const Localization& loc,
                                               double lookahead_m);

}  // namespace sp::rt
