// A track file as the runtime's map (MapView over sim::Track): the driven lane's centre, its
// curvature, width and zone limits, by arc length along the centreline.
#pragma once

#include "runtime/map_view.h"
#include "track_sim/track.h"

namespace sp::rt {

class TrackMap final : public MapView {
 public:
  explicit TrackMap(const sim::Track& track) : track_(track) {}  ///< track outlives the map
  [[nodiscard]] double length_m() const override { return track_.length_m(); }
  [[nodiscard]] double speed_limit_mps(double s_m) const override { return track_.speed_limit_mps(s_m); }
  [[nodiscard]] double lane_curvature_1pm(double s_m) const override { return track_.lane_curvature_1pm(s_m); }
  [[nodiscard]] Pose2 lane_centre(double s_m) const override {
    const Eigen::Vector2d p = track_.lane_point(s_m);
    return {p.x(), p.y(), track_.lane_heading_rad(s_m)};
  }
  [[nodiscard]] double lane_half_width_m(double) const override { return 0.5 * track_.lane_width_m(); }

 private:
  const sim::Track& track_;
};

}  // namespace sp::rt
