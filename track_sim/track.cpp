#include "track_sim/track.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "track_sim/track_loader.h"
#include "track_sim/track_shape.h"

namespace sp::sim {
namespace {

constexpr double kSampleStep_m = 0.25;
constexpr double kConeClearance_m = 0.35;  ///< cones stand this far outside the driven lane

}  // namespace

Track::Track(TrackSpec spec) : spec_(std::move(spec)) {
  validate_track_spec(spec_);  // bounds, closure and overlap before any geometry is built
  build_centreline();
  place_objects();
}

Track Track::load(const std::string& path) { return Track(load_track_spec(path)); }

void Track::build_centreline() {
  std::vector<Eigen::Vector2d> pts;
  Eigen::Vector2d p(spec_.start_x_m, spec_.start_y_m);
  double h = spec_.start_heading_rad;
  pts.push_back(p);
  for (const Segment& seg : spec_.segments) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / 0.05)));
    const double ds = seg.length_m / n;
    const double k = seg.kind == Segment::Kind::Arc
                         ? (seg.angle_rad > 0 ? 1.0 : -1.0) / seg.radius_m
                         : 0.0;
    for (int i = 0; i < n; ++i) {
      if (k == 0.0) {
        p += ds * Eigen::Vector2d(std::cos(h), std::sin(h));
      } else {
        // Exact chord of an arc of length ds.
        const double dh = k * ds;
        const double chord = 2.0 / k * std::sin(dh / 2);
        p += chord * Eigen::Vector2d(std::cos(h + dh / 2), std::sin(h + dh / 2));
        h += dh;
      }
      pts.push_back(p);
    }
  }
  const double gap = (pts.back() - pts.front()).norm();
  const double dh = std::abs(std::remainder(h - spec_.start_heading_rad, 2 * kPi));
  if (gap > kClosureTolerance_m || dh > deg_to_rad(kClosureTolerance_deg)) {
    throw TrackFileError(spec_.source, spec_.segments.back().line, "segments",
                         "segments do not close the loop: the end is " + std::to_string(gap) +
                             " m and " + std::to_string(rad_to_deg(dh)) +
                             " deg away from the start");
  }
  pts.pop_back();
  centre_ = Path(pts, /*closed=*/true, kSampleStep_m);

  // Curvature of the driven lane on the centreline grid, by Menger curvature of lane points.
  const std::size_t n = centre_.size();
  const double ds = centre_.ds_m();
  lane_curvature_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) * ds;
    const Eigen::Vector2d a = lane_point(s - 4 * ds), b = lane_point(s), c = lane_point(s + 4 * ds);
    const double cross = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
    const double denom = (b - a).norm() * (c - b).norm() * (c - a).norm();
    lane_curvature_[i] = denom > 1e-12 ? 2.0 * cross / denom : 0.0;
  }
}

double Track::lane_offset_m(double s_m) const {
  return chicane_offset_m(spec_.chicanes, centre_.wrap(s_m));
}

Eigen::Vector2d Track::point_at(double s_m, double lateral_m) const {
  return centre_.point_at(s_m) + lateral_m * centre_.normal_at(s_m);
}

Eigen::Vector2d Track::lane_point(double s_m) const { return point_at(s_m, lane_offset_m(s_m)); }

double Track::lane_curvature_1pm(double s_m) const {
  const double x = centre_.wrap(s_m) / centre_.ds_m();
  const auto i = static_cast<std::size_t>(x) % lane_curvature_.size();
  const std::size_t k = (i + 1) % lane_curvature_.size();
  const double f = x - std::floor(x);
  return lane_curvature_[i] + f * (lane_curvature_[k] - lane_curvature_[i]);
}

double Track::lane_heading_rad(double s_m) const {
  const Eigen::Vector2d d = lane_point(s_m + 0.5) - lane_point(s_m - 0.5);
  return std::atan2(d.y(), d.x());
}

RoadBounds Track::road_bounds(double s_m) const {
  const double half = spec_.lane_width_m / 2;
  const double d = lane_offset_m(s_m);
  return {std::min(-half, d - half), std::max(half, d + half)};
}

bool Track::on_road(const Eigen::Vector2d& p, double s_hint_m) const {
  const PathProjection pr = centre_.project(p, s_hint_m, 12.0);
  const RoadBounds b = road_bounds(pr.s_m);
  return pr.lateral_m >= b.right_m && pr.lateral_m <= b.left_m;
}

double Track::speed_limit_mps(double s_m) const {
  const double s = centre_.wrap(s_m);
  double kph = spec_.speed_limit_kph;
  for (const SpeedZone& z : spec_.zones)
    if (s >= z.s_from_m && s < z.s_to_m) kph = std::min(kph, z.limit_kph);
  return kph_to_mps(kph);
}

std::vector<double> Track::checkpoint_s() const {
  std::vector<double> out;
  for (int k = 1; k <= spec_.checkpoints; ++k)
    out.push_back(length_m() * static_cast<double>(k) / spec_.checkpoints);
  return out;
}

void Track::place_objects() {
  const double half = spec_.lane_width_m / 2;
  // Chicane cones: a taper line along the closed part of the old lane.
  for (const ChicaneSpec& c : spec_.chicanes) {
    const double sign = c.shift_m > 0 ? 1.0 : -1.0;
    for (double x = 0; x <= c.length_m + 1e-9; x += c.cone_spacing_m) {
      const double s = c.s_m + x;
      const double lat = lane_offset_m(s) - sign * (half + kConeClearance_m);
      if (std::abs(lat) <= half - 0.2) cones_.push_back(point_at(s, lat));
    }
  }
  for (const JerseySpec& j : spec_.jerseys) {
    const double sign = j.side == Side::Left ? 1.0 : -1.0;
    JerseyBlock proto;
    const double lat = sign * (half + j.offset_m + proto.width_m / 2);
    for (double x = proto.length_m / 2; x <= j.length_m - proto.length_m / 2 + 1e-9;
         x += proto.length_m + 0.1) {
      JerseyBlock b = proto;
      b.centre = point_at(j.s_m + x, lat);
      b.heading_rad = centre_.heading_at(j.s_m + x);
      jerseys_.push_back(b);
    }
  }
  for (const AreaSpec& a : spec_.areas) {
    const double sign = a.side == Side::Left ? 1.0 : -1.0;
    AreaPolygon poly;
    poly.kind = a.kind;
    const int n = std::max(2, static_cast<int>(a.length_m / 1.0) + 1);
    for (int i = 0; i < n; ++i) {
      const double s = a.s_m + a.length_m * i / (n - 1);
      poly.corners.push_back(point_at(s, sign * (half + a.offset_m)));
    }
    for (int i = n - 1; i >= 0; --i) {
      const double s = a.s_m + a.length_m * i / (n - 1);
      poly.corners.push_back(point_at(s, sign * (half + a.offset_m + a.depth_m)));
    }
    areas_.push_back(std::move(poly));
  }
}

}  // namespace sp::sim
