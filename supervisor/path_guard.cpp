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

  /// The centreline point `ahead_m` along the polyline from the projection of (px, py) on the
  /// hint's segment (extended along the last segment beyond the end).
  [[nodiscard]] Point2 point_ahead(double px, double py, double ahead_m) const {
    const double t = std::clamp(dist(hint_, px, py).t, 0.0, 1.0);
    const auto len = [&](int i) { return cum_[static_cast<std::size_t>(i + 1)] - cum_[static_cast<std::size_t>(i)]; };
    double target = cum_[static_cast<std::size_t>(hint_)] + t * len(hint_) + ahead_m;
    int i = hint_;
    while (i + 1 < segs_ && cum_[static_cast<std::size_t>(i + 1)] < target) ++i;
    const double u = (target - cum_[static_cast<std::size_t>(i)]) / len(i);  // > 1 beyond the end
    return {a(i).x_m + u * (b(i).x_m - a(i).x_m), a(i).y_m + u * (b(i).y_m - a(i).y_m)};
  }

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

namespace {

/// The footprint at one pose of a prediction against the obstacles and the corridor.
struct PoseCheck {
  PathConflictKind conflict = PathConflictKind::kNone;
  int obstacle_index = -1;
  bool beyond_end = false;  ///< a corner projects beyond the corridor's last point
};

class FootprintChecker {
 public:
  FootprintChecker(const PerceivedObstacles* obstacles, const LaneCorridor* corridor, const PathGuardLimits& l)
      : obstacles_(obstacles),
        corridor_(corridor),
        hl_(0.5 * l.footprint.length_m),
        hw_(0.5 * l.footprint.width_m),
        off_(l.footprint.centre_ahead_of_ref_m),
        reach_m_(std::hypot(hl_ + std::abs(off_), hw_) + l.max_point_spacing_m),
        clearance_m_(l.obstacle_clearance_m) {}

  /// Reference point (x, y), heading (c, s); `track` (the corridor's, or nullptr once it ended)
  /// is advanced to the pose.
  PoseCheck check(double x, double y, double c, double s, CorridorTrack* track, double edge_margin_m = 0.0) const {
    PoseCheck r;
    const double cx = x + c * off_, cy = y + s * off_;  // footprint centre
    if (obstacles_) {
      for (int j = 0; j < obstacles_->count; ++j) {
        const ObstacleReport& o = obstacles_->items[static_cast<std::size_t>(j)];
        const double dx = o.x_m - cx, dy = o.y_m - cy;
        const double ex = std::max(std::abs(dx * c + dy * s) - hl_, 0.0);
        const double ey = std::max(std::abs(-dx * s + dy * c) - hw_, 0.0);
        const double touch = o.radius_m + clearance_m_;
        if (ex * ex + ey * ey <= touch * touch) {
          r.conflict = PathConflictKind::kObstacle;
          r.obstacle_index = j;
          return r;
        }
      }
    }
    if (track) {
      track->advance(x, y);
      for (const double along : {hl_, -hl_}) {
        for (const double across : {hw_, -hw_}) {
          const CorridorTrack::CornerDist cd =
              track->corner(cx + c * along - s * across, cy + s * along + c * across, reach_m_);
          if (cd.beyond_end) {
            r.beyond_end = true;
          } else if (cd.d_m > corridor_->half_width_m - edge_margin_m) {
            r.conflict = PathConflictKind::kCorridorExit;
            return r;
          }
        }
      }
    }
    return r;
  }

  [[nodiscard]] bool has_obstacles() const { return obstacles_ != nullptr; }

 private:
  const PerceivedObstacles* obstacles_;
  const LaneCorridor* corridor_;
  double hl_, hw_, off_, reach_m_, clearance_m_;
};

/// The fallback's recovery from pose (x, y, th) with curvature k0 over `length_m` (see the
/// header): true when it stays clear (the corridor's end counts as clear). `track` is the
/// corridor's track at the pose; without a corridor the recovery holds k0.
bool recovery_clear(const FootprintChecker& checker, std::optional<CorridorTrack> track, double x, double y,
                    double th, double k0, const RecoveryModel& m, double length_m, double step_m, double* k_end) {
  const double k_max = std::abs(m.max_curvature_1pm);
  const double dk_ds = m.rate_1pmps / std::max(m.speed_mps, 1.0);
  double k = k0;
  bool corridor_live = track.has_value();
  for (double done = 0.0; done < length_m && (checker.has_obstacles() || corridor_live);) {
    const double ds = std::min(step_m, length_m - done);
    double k_target = k;
    if (corridor_live) {
      const Point2 p = track->point_ahead(x, y, m.lookahead_m);
      const double dx = p.x_m - x, dy = p.y_m - y;
      const double ly = -std::sin(th) * dx + std::cos(th) * dy;
      k_target = std::clamp(2.0 * ly / std::max(dx * dx + dy * dy, 1e-6), -k_max, k_max);
    }
    const double k_next = k + std::clamp(k_target - k, -dk_ds * ds, dk_ds * ds);
    const double th_mid = th + 0.5 * (k + k_next) * 0.5 * ds;
    x += std::cos(th_mid) * ds;
    y += std::sin(th_mid) * ds;
    th += 0.5 * (k + k_next) * ds;
    k = k_next;
    done += ds;
    const PoseCheck pc =
        checker.check(x, y, std::cos(th), std::sin(th), corridor_live ? &*track : nullptr, m.edge_margin_m);
    if (pc.conflict != PathConflictKind::kNone) return false;
    if (pc.beyond_end) corridor_live = false;
  }
  *k_end = k;
  return true;
}

}  // namespace

RecoveryModel recovery_model(const PathGuardLimits& l, double speed_mps, double command_limit_1pm) {
  const double v_floor = std::max(speed_mps, l.recovery_min_speed_mps);
  return {speed_mps,
          std::min({l.recovery_max_curvature_1pm, command_limit_1pm,
                    l.recovery_max_lateral_accel_mps2 / (v_floor * v_floor)}),
          l.recovery_hold_s,
          l.recovery_rate_1pmps,
          std::max(l.recovery_lookahead_min_m, speed_mps * l.recovery_lookahead_s),
          l.recovery_edge_margin_m};
}

SweptPath predict_swept_path(double curvature_1pm, double horizon_m,
                             const PerceivedObstacles* obstacles, const LaneCorridor* corridor,
                             const PathGuardLimits& limits, const RecoveryModel* recovery) {
  SweptPath out;
  out.obstacles_checked = obstacles != nullptr;
  out.corridor_checked = corridor != nullptr;
  const bool finite = std::isfinite(curvature_1pm) && std::isfinite(horizon_m);
  out.curvature_1pm = finite ? curvature_1pm : 0.0;
  out.horizon_m = finite ? std::clamp(horizon_m, 0.0, limits.max_horizon_m) : 0.0;
  if (!obstacles && !corridor) return out;

  const FootprintChecker checker(obstacles, corridor, limits);
  std::optional<CorridorTrack> track;
  bool corridor_live = corridor != nullptr;
  if (corridor_live) {
    track.emplace(*corridor);
    track->seed(0.0, 0.0);
  }
  // The recovery starts where the hold ends: the corridor's track as it stood there.
  const bool model_recovery = recovery != nullptr && finite && std::isfinite(recovery->speed_mps) &&
                              std::isfinite(recovery->max_curvature_1pm);
  const double hold_m = model_recovery ? std::max(recovery->speed_mps, 0.0) * recovery->hold_s : 0.0;
  std::optional<CorridorTrack> track_at_hold;
  double hold_s_m = -1.0;  // arc length of the recovery's start sample (< 0: not reached yet)

  const int samples = static_cast<int>(std::ceil(out.horizon_m / limits.sample_step_m));
  for (int i = 0; i <= samples && (obstacles || corridor_live); ++i) {
    const double s = std::min(i * limits.sample_step_m, out.horizon_m);
    const ArcPose p = arc_pose(out.curvature_1pm, s);
    const PoseCheck pc = checker.check(p.x, p.y, p.c, p.s, corridor_live ? &*track : nullptr);
    if (pc.conflict != PathConflictKind::kNone) {
      out.conflict = pc.conflict;
      out.conflict_s_m = s;
      out.obstacle_index = pc.obstacle_index;
      break;
    }
    if (pc.beyond_end) {
      out.corridor_end_m = s;
      corridor_live = false;  // nothing is known beyond the corridor's last point
    }
    if (model_recovery && hold_s_m < 0.0 && s >= hold_m) {
      hold_s_m = s;
      if (corridor_live) track_at_hold.emplace(*track);
    }
  }
  if (out.conflict == PathConflictKind::kNone || !model_recovery || hold_s_m < 0.0) return out;

  // Recovery: the fallback steering from the pose at the hold's end.
  const ArcPose start = arc_pose(out.curvature_1pm, hold_s_m);
  double k_end = 0.0;
  if (recovery_clear(checker, track_at_hold, start.x, start.y, std::atan2(start.s, start.c), out.curvature_1pm,
                     *recovery, out.horizon_m - hold_s_m, limits.sample_step_m, &k_end)) {
    out.recoverable = true;
    out.recovery_curvature_1pm = k_end;
  }
  return out;
}

}  // namespace sp::sup
