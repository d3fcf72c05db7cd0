// A planar reference path sampled at a fixed arc-length step, open or closed (a loop).
//
// Contract: s is arc length in metres from the first sample. On a closed path every query
// wraps s into [0, length); on an open one it clamps. Curvature is positive for left turns.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sp::sim {

struct PathProjection {
  double s_m = 0.0;        ///< arc length of the closest point
  double lateral_m = 0.0;  ///< signed offset of the query point, positive to the left
};

class Path {
 public:
  Path() = default;
  /// Resamples the polyline `points` at `ds_m`. Throws std::invalid_argument on < 2 points.
  Path(const std::vector<Eigen::Vector2d>& points, bool closed, double ds_m = 0.25);

  [[nodiscard]] double length_m() const { return length_m_; }
  [[nodiscard]] bool closed() const { return closed_; }
  [[nodiscard]] double ds_m() const { return ds_m_; }
  [[nodiscard]] std::size_t size() const { return pts_.size(); }

  [[nodiscard]] double wrap(double s_m) const;
  [[nodiscard]] Eigen::Vector2d point_at(double s_m) const;
  [[nodiscard]] double heading_at(double s_m) const;
  [[nodiscard]] double curvature_at(double s_m) const;
  /// Unit normal pointing left of the direction of travel.
  [[nodiscard]] Eigen::Vector2d normal_at(double s_m) const;

  /// Closest point over the whole path (O(n)).
  [[nodiscard]] PathProjection project(const Eigen::Vector2d& p) const;
  /// Closest point within +-window_m of s_hint_m (O(window)); use when tracking a vehicle.
  [[nodiscard]] PathProjection project(const Eigen::Vector2d& p, double s_hint_m,
                                       double window_m) const;

  /// Signed forward distance from a to b along the path, in (-L/2, L/2] on a closed path.
  [[nodiscard]] double forward_distance(double s_from_m, double s_to_m) const;

  [[nodiscard]] const std::vector<Eigen::Vector2d>& points() const { return pts_; }

 private:
  PathProjection project_segment(const Eigen::Vector2d& p, std::size_t i) const;
  [[nodiscard]] std::size_t index_of(double s_m, double& frac) const;

  std::vector<Eigen::Vector2d> pts_;
  std::vector<double> heading_;
  std::vector<double> curvature_;
  double ds_m_ = 0.25;
  double length_m_ = 0.0;
  bool closed_ = false;
};

}  // namespace sp::sim
