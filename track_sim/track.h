// A built track: the centreline from the spec's segments, the driven lane (the centreline moved
// sideways by the chicanes), the asphalt's extent, and the static objects placed on it.
//
// Contract: constructing a Track runs validate_track_spec() first, so a spec from any source
// (a file, the generator, a reversal) that is out of bounds, does not close or overlaps itself
// throws TrackFileError before any geometry is built. All s_m arguments are wrapped onto the lap.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "track_sim/path.h"
#include "track_sim/track_spec.h"

namespace sp::sim {

struct JerseyBlock {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  double length_m = 2.0;
  double width_m = 0.6;
};

struct AreaPolygon {
  AreaSpec::Kind kind = AreaSpec::Kind::Grass;
  std::vector<Eigen::Vector2d> corners;
};

/// Lateral extent of the asphalt at some s, relative to the centreline (left positive).
struct RoadBounds {
  double right_m = 0.0;  ///< <= 0
  double left_m = 0.0;   ///< >= 0
};

class Track {
 public:
  explicit Track(TrackSpec spec);
  /// load_track_spec() + build; throws TrackFileError.
  static Track load(const std::string& path);

  [[nodiscard]] const TrackSpec& spec() const { return spec_; }
  [[nodiscard]] const std::string& name() const { return spec_.name; }
  [[nodiscard]] const Path& centreline() const { return centre_; }
  [[nodiscard]] double length_m() const { return centre_.length_m(); }
  [[nodiscard]] double lane_width_m() const { return spec_.lane_width_m; }

  /// Sideways shift of the driven lane from the centreline (chicanes), left positive.
  [[nodiscard]] double lane_offset_m(double s_m) const;
  /// A point of the driven lane's centre, and its curvature (1/m, left positive).
  [[nodiscard]] Eigen::Vector2d lane_point(double s_m) const;
  [[nodiscard]] double lane_curvature_1pm(double s_m) const;
  [[nodiscard]] double lane_heading_rad(double s_m) const;

  [[nodiscard]] RoadBounds road_bounds(double s_m) const;
  /// True when p lies on the asphalt (p's own projection onto the centreline is used).
  [[nodiscard]] bool on_road(const Eigen::Vector2d& p, double s_hint_m) const;

  /// The legal limit at s: the track's global cap, lowered by any speed zone covering s.
  [[nodiscard]] double speed_limit_mps(double s_m) const;

  [[nodiscard]] const std::vector<Eigen::Vector2d>& cones() const { return cones_; }
  [[nodiscard]] const std::vector<JerseyBlock>& jersey_blocks() const { return jerseys_; }
  [[nodiscard]] const std::vector<AreaPolygon>& areas() const { return areas_; }
  /// Arc lengths of the ordered checkpoints; the last one is the finish line (s = length).
  [[nodiscard]] std::vector<double> checkpoint_s() const;

  /// Pose on the centreline at s, offset sideways by lateral_m.
  [[nodiscard]] Eigen::Vector2d point_at(double s_m, double lateral_m) const;

 private:
  void build_centreline();
  void place_objects();

  TrackSpec spec_;
  Path centre_;
  std::vector<double> lane_curvature_;  ///< on the centreline's sample grid
  std::vector<Eigen::Vector2d> cones_;
  std::vector<JerseyBlock> jerseys_;
  std::vector<AreaPolygon> areas_;
};

}  // namespace sp::sim
