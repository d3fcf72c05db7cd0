// The map as the runtime sees it: a closed lap parameterised by arc length. The supervisor's
// zone cap, curvature preview, lane corridor and the map-path lateral fallback are read from
// it at the localised arc length (map_inputs.h). A track file is one such map (the simulator
// side adapts sim::Track, runtime/sim/track_map.h); a real car uses the survey of its test
// track the same way.
//
// Contract: every query takes any finite s (wrapped onto the lap); implementations are pure.
#pragma once

#include "common/vehicle_state.h"

namespace sp::rt {

class MapView {
 public:
  virtual ~MapView() = default;
  [[nodiscard]] virtual double length_m() const = 0;
  /// Speed limit of the zone at s (+inf: none).
  [[nodiscard]] virtual double speed_limit_mps(double s_m) const = 0;
  /// Curvature of the driven lane's centre at s (positive turns left).
  [[nodiscard]] virtual double lane_curvature_1pm(double s_m) const = 0;
  /// Pose of the driven lane's centre at s (heading along the driving direction).
  [[nodiscard]] virtual Pose2 lane_centre(double s_m) const = 0;
  /// Half width of the drivable lane at s.
  [[nodiscard]] virtual double lane_half_width_m(double s_m) const = 0;
};

}  // namespace sp::rt
