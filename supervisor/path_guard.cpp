#include "supervisor/path_guard.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sp::sup {
namespace {

/// One row per rule: the input is trustworthy only when every row holds.
struct InputRule {
  bool holds;
  const char* what;  // for the reader of the table; the fault names the input
};

template <std::size_t N>
bool all_hold(const InputRule (&rules)[N]) {
  return std::all_of(std::begin(rules), std::end(rules), [](const InputRule& r) { return r.holds; });
}

bool fresh(double t_s, double stamp_s, const PathGuardLimits& l) {
  const double age_s = t_s - stamp_s;
  return std::isfinite(age_s) && age_s >= -l.future_tolerance_s && age_s <= l.stale_age_s;
}

bool obstacles_well_formed(const PerceivedObstacles& o, const PathGuardLimits& l) {
  if (o.count < 0 || o.count > kMaxObstacles) return false;
  for (int i = 0; i < o.count; ++i) {
    const ObstacleReport& r = o.items[static_cast<std::size_t>(i)];
    if (!std::isfinite(r.x_m) || !std::isfinite(r.y_m) || !std::isfinite(r.radius_m) ||
        r.radius_m < 0.0 || r.radius_m > l.max_obstacle_radius_m) {
      return false;
    }
  }
  return true;
}

bool corridor_well_formed(const LaneCorridor& c, const PathGuardLimits& l) {
  if (c.count < 2 || c.count > kMaxCorridorPoints) return false;
  if (!(std::isfinite(c.half_width_m) && c.half_width_m > 0.0)) return false;
  constexpr double kMinSpacing_m = 1e-3;  // a repeated point has no direction
  for (int i = 0; i < c.count; ++i) {
    const Point2& p = c.centreline[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return false;
    if (i == 0) continue;
    const Point2& q = c.centreline[static_cast<std::size_t>(i - 1)];
    const double spacing = std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
    if (!(spacing > kMinSpacing_m && spacing <= l.max_point_spacing_m)) return false;
  }
  return true;
}

/// Pose on the arc: position and heading (cos, sin). (1 - cos)/k as 2 sin^2(ks/2)/k keeps
/// precision for small curvatures.
struct ArcPose {
  double x, y, c, s;
};
ArcPose arc_pose(double k, double s_m) {
  if (std::abs(k) < 1e-12) return {s_m, 0.0, 1.0, 0.0};
  const double th = k * s_m;
  const double half = std::sin(0.5 * th);
  return {std::sin(th) / k, 2.0 * half * half / k, std::cos(th), std::sin(th)};
}

/// The polyline with forward-tracked nearest segment (see the header's contract).
class CorridorTrack {
 public:
  explicit CorridorTrack(const LaneCorridor& c) : c_(c), segs_(c.count - 1) {
    cum_[0] = 0.0;
    for (int i = 0; i < segs_; ++i) {
      cum_[static_cast<std::size_t>(i + 1)] =
          cum_[static_cast<std::size_t>(i)] + std::hypot(b(i).x_m - a(i).x_m, b(i).y_m - a(i).y_m);
    }
  }

  struct SegDist {
    double d_m;
    double t;  // unclamped projection parameter on the segment
  };

  SegDist dist(int i, double px, double py) const {
    const double ax = a(i).x_m, ay = a(i).y_m;
    const double abx = b(i).x_m - ax, aby = b(i).y_m - ay;
    const double t = ((px - ax) * abx + (py - ay) * aby) / (abx * abx + aby * aby);
    double tc = t;
    if (i > 0) tc = std::max(tc, 0.0);          // the first segment extends backwards
    if (i < segs_ - 1) tc = std::min(tc, 1.0);  // the last segment extends forwards
    return {std::hypot(px - (ax + tc * abx), py - (ay + tc * aby)), t};
  }

  /// Nearest segment over the whole polyline (once per tick, for the car as it stands).
  void seed(double px, double py) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < segs_; ++i) {
      const double d = dist(i, px, py).d_m;
      if (d < best) best = d, hint_ = i;
    }
  }

  [[nodiscard]] int hint() const { return hint_; }

  /// Moves the hint forward while the next segment is at least as near to the reference point.
  void advance(double px, double py) {
    while (hint_ + 1 < segs_ && dist(hint_ + 1, px, py).d_m <= dist(hint_, px, py).d_m) ++hint_;
  }

  struct CornerDist {
    double d_m;
    bool beyond_end;
  };

  /// Distance of a corner to the polyline within `reach_m` (arc length) of the hint.
  CornerDist corner(double px, double py, double reach_m) const {
    const double here = cum_[static_cast<std::size_t>(hint_)];
    int lo = hint_, hi = hint_;
    while (lo > 0 && here - cum_[static_cast<std::size_t>(lo)] <= reach_m) --lo;
    while (hi + 1 < segs_ && cum_[static_cast<std::size_t>(hi + 1)] - here <= reach_m) ++hi;
    CornerDist best{std::numeric_limits<double>::infinity(), false};
    for (int i = lo; i <= hi; ++i) {
      const SegDist sd = dist(i, px, py);
      if (sd.d_m < best.d_m) best = {sd.d_m, i == segs_ - 1 && sd.t > 1.0};
    }
    return best;
  }

 private:
  const Point2& a(int i) const { return c_.centreline[static_cast<std::size_t>(i)]; }
  const Point2& b(int i) const { return c_.centreline[static_cast<std::size_t>(i + 1)]; }

  const LaneCorridor& c_;
  int segs_;
  int hint_ = 0;
  std::array<double, kMaxCorridorPoints> cum_{};
};

}  // namespace

PathInputCheck check_path_inputs(double t_s, const PerceivedObstacles& obstacles,
                                 bool obstacles_required, const LaneCorridor& corridor,
                                 bool corridor_required, const PathGuardLimits& limits) {
  PathInputCheck r;
  const InputRule obstacle_rules[] = {
      {obstacles.valid, "reported"},
      {fresh(t_s, obstacles.stamp_s, limits), "stamp neither stale nor in the future"},
      {obstacles_well_formed(obstacles, limits), "count in [0, 32], finite items, radius in [0, max]"},
  };
  const InputRule corridor_rules[] = {
      {corridor.valid, "reported"},
      {fresh(t_s, corridor.stamp_s, limits), "stamp neither stale nor in the future"},
      {corridor_well_formed(corridor, limits), "count in [2, 64], half width > 0, finite points, spacing in (0, max]"},
  };
  r.obstacles_usable = all_hold(obstacle_rules);
  r.corridor_usable = all_hold(corridor_rules);
  // Not reported and not required: unavailable, not a fault.
  r.faults.set(Fault::kObstaclesInputInvalid,
               !r.obstacles_usable && (obstacles.valid || obstacles_required));
  r.faults.set(Fault::kCorridorInputInvalid,
               !r.corridor_usable && (corridor.valid || corridor_required));
  return r;
}

const char* path_conflict_name(PathConflictKind k) {
  switch (k) {
    case PathConflictKind::kNone: return "none";
    case PathConflictKind::kObstacle: return "obstacle";
    case PathConflictKind::kCorridorExit: return "corridor_exit";
  }
  return "unknown";
}

double corridor_offset_m(const LaneCorridor& c) {
  if (c.count < 2 || c.count > kMaxCorridorPoints) return std::numeric_limits<double>::quiet_NaN();
  CorridorTrack track(c);
  track.seed(0.0, 0.0);
  const int i = track.hint();
  const Point2& a = c.centreline[static_cast<std::size_t>(i)];
  const Point2& b = c.centreline[static_cast<std::size_t>(i + 1)];
  const double cross = (b.x_m - a.x_m) * (0.0 - a.y_m) - (b.y_m - a.y_m) * (0.0 - a.x_m);
  const double d = track.dist(i, 0.0, 0.0).d_m;
  return cross >= 0.0 ? d : -d;
}

SweptPath predict_swept_path(double curvature_1pm, double horizon_m,
                             const PerceivedObstacles* obstacles, const LaneCorridor* corridor,
                             const PathGuardLimits& limits) {
  SweptPath out;
  out.obstacles_checked = obstacles != nullptr;
  out.corridor_checked = corridor != nullptr;
  const bool finite = std::isfinite(curvature_1pm) && std::isfinite(horizon_m);
  out.curvature_1pm = finite ? curvature_1pm : 0.0;
  out.horizon_m = finite ? std::clamp(horizon_m, 0.0, limits.max_horizon_m) : 0.0;
  if (!obstacles && !corridor) return out;

  const VehicleFootprint& fp = limits.footprint;
  const double hl = 0.5 * fp.length_m, hw = 0.5 * fp.width_m, off = fp.centre_ahead_of_ref_m;
  const double reach_m = std::hypot(hl + std::abs(off), hw) + limits.max_point_spacing_m;

  std::optional<CorridorTrack> track;
  bool corridor_live = corridor != nullptr;
  if (corridor_live) {
    track.emplace(*corridor);
    track->seed(0.0, 0.0);
  }

  const int samples = static_cast<int>(std::ceil(out.horizon_m / limits.sample_step_m));
  for (int i = 0; i <= samples && (obstacles || corridor_live); ++i) {
    const double s = std::min(i * limits.sample_step_m, out.horizon_m);
    const ArcPose p = arc_pose(out.curvature_1pm, s);
    const double cx = p.x + p.c * off, cy = p.y + p.s * off;  // footprint centre

    if (obstacles) {
      for (int j = 0; j < obstacles->count; ++j) {
        const ObstacleReport& o = obstacles->items[static_cast<std::size_t>(j)];
        const double dx = o.x_m - cx, dy = o.y_m - cy;
        const double ex = std::max(std::abs(dx * p.c + dy * p.s) - hl, 0.0);
        const double ey = std::max(std::abs(-dx * p.s + dy * p.c) - hw, 0.0);
        const double touch = o.radius_m + limits.obstacle_clearance_m;
        if (ex * ex + ey * ey <= touch * touch) {
          out.conflict = PathConflictKind::kObstacle;
          out.conflict_s_m = s;
          out.obstacle_index = j;
          return out;
        }
      }
    }

    if (corridor_live) {
      track->advance(p.x, p.y);
      bool beyond = false;
      for (const double along : {hl, -hl}) {
        for (const double across : {hw, -hw}) {
          const double x = cx + p.c * along - p.s * across;
          const double y = cy + p.s * along + p.c * across;
          const CorridorTrack::CornerDist cd = track->corner(x, y, reach_m);
          if (cd.beyond_end) {
            beyond = true;
          } else if (cd.d_m > corridor->half_width_m) {
            out.conflict = PathConflictKind::kCorridorExit;
            out.conflict_s_m = s;
            return out;
          }
        }
      }
      if (beyond) {
        out.corridor_end_m = s;
        corridor_live = false;  // nothing is known beyond the corridor's last point
      }
    }
  }
  return out;
}

}  // namespace sp::sup
