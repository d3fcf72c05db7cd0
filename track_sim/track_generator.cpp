#include "track_sim/track_generator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/units.h"
#include "track_sim/rng.h"
#include "track_sim/track.h"
#include "track_sim/track_loader.h"
#include "track_sim/track_shape.h"

namespace sp::sim {
namespace {

constexpr double kStartClear_m = 15.0;       ///< no lane feature this close to the start line
constexpr double kBarrierFrom_m = 110.0;     ///< barriers and triangles: past the lead's stretch
constexpr double kJerseyClearance_m = 0.5;   ///< from any other part of the road
constexpr double kAreaClearance_m = 0.3;
constexpr int kMaxJerseysPerTrack = 12;      ///< TrackGenConfig::jerseys_max's bound

double round_to(double v, double step) { return std::round(v / step) * step; }

/// A segment as a stretch of s.
struct Stretch {
  double s0_m = 0.0;
  double s1_m = 0.0;
  bool straight = true;
  double turn_sign = 0.0;  ///< +1 left turn, -1 right turn
  [[nodiscard]] double length_m() const { return s1_m - s0_m; }
};

/// Reserved stretches of s (half-open), for one lane or one side of the road.
class Occupancy {
 public:
  [[nodiscard]] bool free(double a, double b) const {
    return std::none_of(taken_.begin(), taken_.end(),
                        [&](const auto& t) { return a < t.second && t.first < b; });
  }
  void take(double a, double b) { taken_.emplace_back(a, b); }

 private:
  std::vector<std::pair<double, double>> taken_;
};

/// Integer turn angles (signed, degrees) summing to +-360, or empty when the draw fails.
std::vector<int> draw_turn_angles(Rng& rng, const TrackGenConfig& cfg) {
  const int dir = rng.bernoulli(0.5) ? 1 : -1;
  const double u = rng.uniform();
  const int counter_n = u < 0.3 ? 0 : (u < 0.75 ? 1 : 2);
  std::vector<int> turns;
  int counter_sum = 0;
  for (int i = 0; i < counter_n; ++i) {
    const int a = 5 * rng.uniform_int(cfg.angle_min_deg / 5, std::min(120, cfg.angle_max_deg) / 5);
    counter_sum += a;
    turns.push_back(-dir * a);
  }
  const int target = 360 + counter_sum;
  const int m_min = std::max({(target + cfg.angle_max_deg - 1) / cfg.angle_max_deg, cfg.turns_min - counter_n, 2});
  const int m_max = std::min(target / cfg.angle_min_deg, cfg.turns_max - counter_n);
  if (m_min > m_max) return {};
  const int m = rng.uniform_int(m_min, m_max);
  // Draw, scale towards the sum within the bounds, round to 5 deg, then hand out the residue.
  std::vector<double> x(static_cast<std::size_t>(m));
  for (double& v : x) v = rng.uniform(cfg.angle_min_deg, cfg.angle_max_deg);
  for (int it = 0; it < 30; ++it) {
    double sum = 0;
    for (double v : x) sum += v;
    for (double& v : x) v = std::clamp(v * target / sum, double(cfg.angle_min_deg), double(cfg.angle_max_deg));
  }
  std::vector<int> main(x.size());
  int sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += main[i] = 5 * static_cast<int>(std::lround(x[i] / 5));
  for (int guard = 0; sum != target && guard < 1000; ++guard) {
    const int step = sum < target ? 5 : -5;
    auto& v = main[static_cast<std::size_t>(rng.uniform_int(0, m - 1))];
    if (v + step >= cfg.angle_min_deg && v + step <= cfg.angle_max_deg) {
      v += step;
      sum += step;
    }
  }
  if (sum != target) return {};
  for (int a : main) turns.push_back(dir * a);
  for (std::size_t i = turns.size(); i > 1; --i)  // Fisher-Yates with our Rng
    std::swap(turns[i - 1], turns[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(i) - 1))]);
  return turns;
}

/// Straight lengths L nearest to L0 with sum(L_i u_i) = b and L_i >= l_min (active set).
bool solve_straights(const std::vector<double>& heading_rad, double bx, double by,
                     const std::vector<double>& l0, double l_min, std::vector<double>& l) {
  const std::size_t n = l0.size();
  std::vector<bool> fixed(n, false);
  l = l0;
  for (std::size_t iter = 0; iter <= n; ++iter) {
    double m00 = 0, m01 = 0, m11 = 0, rx = bx, ry = by;
    for (std::size_t i = 0; i < n; ++i) {
      const double c = std::cos(heading_rad[i]), s = std::sin(heading_rad[i]);
      const double li = fixed[i] ? l_min : l0[i];
      rx -= li * c;
      ry -= li * s;
      if (fixed[i]) continue;
      m00 += c * c;
      m01 += c * s;
      m11 += s * s;
    }
    const double det = m00 * m11 - m01 * m01;
    if (std::abs(det) < 1e-6) return false;
    const double lx = (m11 * rx - m01 * ry) / det;
    const double ly = (-m01 * rx + m00 * ry) / det;
    std::size_t worst = n;
    for (std::size_t i = 0; i < n; ++i) {
      l[i] = fixed[i] ? l_min : l0[i] + std::cos(heading_rad[i]) * lx + std::sin(heading_rad[i]) * ly;
      if (!fixed[i] && l[i] < l_min && (worst == n || l[i] < l[worst])) worst = i;
    }
    if (worst == n) return true;
    fixed[worst] = true;
  }
  return false;
}

/// The bare loop (segments, start) for one draw, or nullopt.
std::optional<TrackSpec> draw_loop(Rng& rng, const TrackGenConfig& cfg) {
  const std::vector<int> turns = draw_turn_angles(rng, cfg);
  if (turns.empty()) return std::nullopt;
  const std::size_t n = turns.size();
  std::vector<double> radius(n), heading(n), l0(n);
  double h = 0.0, bx = 0.0, by = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    radius[i] = round_to(rng.uniform(cfg.radius_min_m, cfg.radius_max_m), 0.5);
    heading[i] = h;  // of the straight before turn i
    Segment arc;
    arc.kind = Segment::Kind::Arc;
    arc.radius_m = radius[i];
    arc.angle_rad = deg_to_rad(turns[i]);
    arc.length_m = radius[i] * std::abs(arc.angle_rad);
    const ShapePose e = segment_end({0.0, 0.0, h}, arc);
    bx -= e.x_m;
    by -= e.y_m;
    h += arc.angle_rad;
    l0[i] = rng.bernoulli(0.55) ? rng.uniform(cfg.straight_min_m, 30.0) : rng.uniform(30.0, 80.0);
  }
  const auto long_i = static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(n) - 1));
  l0[long_i] = rng.uniform(75.0, 100.0);  // room for a chicane
  std::vector<double> len;
  if (!solve_straights(heading, bx, by, l0, cfg.straight_min_m, len)) return std::nullopt;
  for (double& l : len) l = round_to(l, 0.001);

  // Start in the middle part of a straight of >= 20 m (the car starts a little before the line).
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < n; ++i)
    if (len[i] >= 20.0 && i != long_i) starts.push_back(i);
  if (starts.empty()) return std::nullopt;
  const std::size_t k = starts[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(starts.size()) - 1))];
  const double first = round_to(len[k] * rng.uniform(0.3, 0.7), 0.001);

  TrackSpec spec;
  spec.lane_width_m = cfg.lane_width_m;
  spec.start_heading_rad = deg_to_rad(rng.uniform_int(0, 359));
  auto add_straight = [&](double l) {
    Segment s;
    s.kind = Segment::Kind::Straight;
    s.length_m = l;
    spec.segments.push_back(s);
  };
  add_straight(first);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = (k + j) % n;
    Segment arc;
    arc.kind = Segment::Kind::Arc;
    arc.radius_m = radius[i];
    arc.angle_rad = deg_to_rad(turns[i]);
    arc.length_m = radius[i] * std::abs(arc.angle_rad);
    spec.segments.push_back(arc);
    if (j + 1 < n) add_straight(len[(i + 1) % n]);
  }
  add_straight(round_to(len[k] - first, 0.001));
  for (std::size_t i = 0; i < spec.segments.size(); ++i) spec.segments[i].line = static_cast<int>(i) + 1;

  double lap = 0.0;
  for (const Segment& s : spec.segments) lap += s.length_m;
  if (lap < cfg.lap_min_m || lap > cfg.lap_max_m) return std::nullopt;
  try {
    check_closure(spec);
    TrackSpec wide = spec;  // other parts of the road stay clear_width_m away
    wide.lane_width_m = cfg.clear_width_m;
    check_no_overlap(wide);
  } catch (const TrackFileError&) {
    return std::nullopt;
  }
  return spec;
}

std::vector<Stretch> stretches_of(const TrackSpec& spec) {
  std::vector<Stretch> out;
  double s = 0.0;
  for (const Segment& seg : spec.segments) {
    Stretch st;
    st.s0_m = s;
    st.s1_m = s + seg.length_m;
    st.straight = seg.kind == Segment::Kind::Straight;
    st.turn_sign = st.straight ? 0.0 : (seg.angle_rad > 0 ? 1.0 : -1.0);
    out.push_back(st);
    s += seg.length_m;
  }
  return out;
}

/// How far outside the asphalt p is (negative: on it), against the nearest part of the road.
double clearance_m(const Track& t, const Eigen::Vector2d& p) {
  const PathProjection pr = t.centreline().project(p);
  const RoadBounds b = t.road_bounds(pr.s_m);
  return pr.lateral_m >= 0 ? pr.lateral_m - b.left_m : b.right_m - pr.lateral_m;
}

/// The features on a bare loop. `bare` is the loop's Track (chicanes included) for clearances.
class FeaturePlacer {
 public:
  FeaturePlacer(Rng& rng, TrackSpec& spec, const TrackGenConfig& cfg)
      : rng_(rng), spec_(spec), cfg_(cfg), stretches_(stretches_of(spec)) {
    for (const Segment& s : spec.segments) lap_m_ += s.length_m;
    lane_.take(-1.0, kStartClear_m);
    lane_.take(lap_m_ - kStartClear_m, lap_m_ + 1.0);
  }

  /// A start s for `need_m` of lane on a straight, at least `into_m` past the straight's start
  /// and `from_m` into the lap, with [s - reserve_before_m, s + need_m + reserve_after_m) free.
  std::optional<double> lane_slot(double need_m, double into_m, double reserve_before_m,
                                  double reserve_after_m, double from_m) {
    for (int tries = 0; tries < 60; ++tries) {
      const Stretch& st = random_stretch(true);
      const double lo = std::max(st.s0_m + into_m, from_m);
      const double hi = st.s1_m - 4.0 - need_m;
      if (hi < lo) continue;
      const double s = round_to(rng_.uniform(lo, hi), 0.1);
      if (lane_.free(s - reserve_before_m, s + need_m + reserve_after_m)) return s;
    }
    return std::nullopt;
  }

  void chicane() {
    ChicaneSpec c;
    c.length_m = round_to(rng_.uniform(36.0, 48.0), 0.5);
    c.ramp_m = round_to(rng_.uniform(cfg_.chicane_ramp_min_m, std::min(cfg_.chicane_ramp_max_m, c.length_m / 2 - 3.0)), 0.5);
    c.shift_m = round_to(rng_.uniform(cfg_.chicane_shift_min_m, cfg_.chicane_shift_max_m), 0.1) *
                (rng_.bernoulli(0.5) ? 1.0 : -1.0);
    c.cone_spacing_m = round_to(rng_.uniform(1.5, 2.5), 0.1);
    // A taper too tight for the car or the loader is lengthened to the shortest that is not.
    const double r_min = std::max(spec_.lane_width_m / 2, cfg_.chicane_radius_min_m);
    c.ramp_m = chicane_ramp_for_radius_m(c.shift_m, c.ramp_m, r_min, c.length_m / 2);
    auto s = lane_slot(c.length_m, 5.0, 6.0, 6.0, 0.0);
    for (int shorter = 0; !s && shorter < 3; ++shorter) {  // a shorter chicane on a shorter straight
      c.length_m = std::max(30.0, c.length_m - 6.0);
      c.ramp_m = std::min(c.ramp_m, c.length_m / 2 - 3.0);
      s = lane_slot(c.length_m, 5.0, 6.0, 6.0, 0.0);
    }
    if (!s) return;
    c.s_m = *s;
    lane_.take(c.s_m - 10.0, c.s_m + c.length_m + 10.0);
    for (Occupancy* o : {&left_, &right_}) o->take(c.s_m - 2.0, c.s_m + c.length_m + 2.0);
    spec_.chicanes.push_back(c);
  }

  void barrier() {
    auto s = lane_slot(1.0, 10.0, 30.0, 10.0, kBarrierFrom_m);
    if (!s) s = lane_slot(1.0, 10.0, 30.0, 10.0, 0.0);
    if (!s) return;
    BarrierSpec b;
    b.s_m = *s;
    b.pivot_side = rng_.bernoulli(0.5) ? Side::Left : Side::Right;
    b.close_probability = round_to(rng_.uniform(0.4, 0.7), 0.05);
    b.closed_min_s = 3.0;
    b.closed_max_s = round_to(rng_.uniform(6.0, 10.0), 0.5);
    b.trigger_distance_m = 42.0;
    lane_.take(b.s_m - 30.0, b.s_m + 10.0);
    (b.pivot_side == Side::Left ? left_ : right_).take(b.s_m - 3.0, b.s_m + 3.0);
    spec_.barriers.push_back(b);
  }

  void triangle() {
    auto s = lane_slot(1.0, 10.0, 28.0, 8.0, kBarrierFrom_m);
    if (!s) s = lane_slot(1.0, 10.0, 28.0, 8.0, 0.0);
    if (!s) return;
    TriangleSpec t;
    t.s_m = *s;
    t.probability = round_to(rng_.uniform(0.2, 0.4), 0.05);
    t.wait_min_s = 3.0;
    t.wait_max_s = round_to(rng_.uniform(6.0, 9.0), 0.5);
    lane_.take(t.s_m - 28.0, t.s_m + 8.0);
    spec_.triangles.push_back(t);
  }

  /// A lead vehicle that leaves before the first barrier or triangle (it does not stop for them).
  void lead_vehicle() {
    LeadVehicleSpec l;
    l.probability = round_to(rng_.uniform(0.2, 0.35), 0.05);
    l.start_gap_m = round_to(rng_.uniform(28.0, 38.0), 0.5);
    l.speed_min_kph = round_to(rng_.uniform(12.0, 15.0), 0.5);
    l.speed_max_kph = round_to(rng_.uniform(20.0, 25.0), 0.5);
    double first_hazard = lap_m_;
    for (const auto& b : spec_.barriers) first_hazard = std::min(first_hazard, b.s_m);
    for (const auto& t : spec_.triangles) first_hazard = std::min(first_hazard, t.s_m);
    const double leave_max = first_hazard - 15.0;
    const double leave_min = l.start_gap_m + 45.0;
    if (leave_max < leave_min) return;
    l.leave_s_m = round_to(rng_.uniform(leave_min, leave_max), 0.5);
    // A stop on a straight between its spawn and its exit, when one fits.
    for (int tries = 0; tries < 20 && rng_.bernoulli(0.7); ++tries) {
      const Stretch& st = random_stretch(true);
      const double lo = std::max(st.s0_m + 10.0, l.start_gap_m + 20.0);
      const double hi = std::min(st.s1_m - 5.0, l.leave_s_m - 20.0);
      if (hi <= lo) continue;
      l.stop_s_m = round_to(rng_.uniform(lo, hi), 0.5);
      l.stop_min_s = 2.0;
      l.stop_max_s = round_to(rng_.uniform(4.0, 6.0), 0.5);
      break;
    }
    spec_.leads.push_back(l);
  }

  /// Jersey barriers beside a straight or on the outside of a turn, clear of the rest of the road.
  void jersey(const Track& bare) {
    for (int tries = 0; tries < 30; ++tries) {
      const Stretch& st = random_stretch(rng_.bernoulli(0.6));
      JerseySpec j;
      j.side = st.straight ? (rng_.bernoulli(0.5) ? Side::Left : Side::Right)
                           : (st.turn_sign > 0 ? Side::Right : Side::Left);
      j.length_m = round_to(std::min(rng_.uniform(10.0, 30.0), st.length_m() - 4.0), 0.5);
      if (j.length_m < 6.0) continue;
      j.s_m = round_to(rng_.uniform(st.s0_m + 2.0, st.s1_m - 2.0 - j.length_m), 0.1);
      j.offset_m = round_to(rng_.uniform(0.6, 1.5), 0.1);
      Occupancy& side = j.side == Side::Left ? left_ : right_;
      if (!side.free(j.s_m, j.s_m + j.length_m)) continue;
      const double sign = j.side == Side::Left ? 1.0 : -1.0;
      const double half = spec_.lane_width_m / 2;
      bool clear = true;
      for (double x = 0; x <= j.length_m && clear; x += 1.0)
        for (const double lat : {half + j.offset_m, half + j.offset_m + 0.6})
          clear = clear && clearance_m(bare, bare.point_at(j.s_m + x, sign * lat)) >= kJerseyClearance_m;
      if (!clear) continue;
      side.take(j.s_m - 1.0, j.s_m + j.length_m + 1.0);
      spec_.jerseys.push_back(j);
      return;
    }
  }

  /// A grass or parking area, its depth cut until it is clear of the rest of the road.
  void area(AreaSpec::Kind kind, const Track& bare) {
    for (int tries = 0; tries < 30; ++tries) {
      const Stretch& st = random_stretch(rng_.bernoulli(0.7));
      AreaSpec a;
      a.kind = kind;
      a.side = st.straight ? (rng_.bernoulli(0.5) ? Side::Left : Side::Right)
                           : (st.turn_sign > 0 ? Side::Right : Side::Left);
      a.length_m = round_to(std::min(rng_.uniform(15.0, 60.0), st.length_m()), 0.5);
      if (a.length_m < 8.0) continue;
      a.s_m = round_to(rng_.uniform(st.s0_m, st.s1_m - a.length_m), 0.1);
      a.offset_m = round_to(rng_.uniform(0.5, 3.0), 0.1);
      a.depth_m = round_to(kind == AreaSpec::Kind::Parking ? rng_.uniform(5.0, 8.0) : rng_.uniform(4.0, 12.0), 0.5);
      Occupancy& side = a.side == Side::Left ? left_ : right_;
      if (!side.free(a.s_m, a.s_m + a.length_m)) continue;
      const double sign = a.side == Side::Left ? 1.0 : -1.0;
      const double half = spec_.lane_width_m / 2;
      for (; a.depth_m >= 3.0; a.depth_m = round_to(a.depth_m * 0.7, 0.5)) {
        bool clear = true;
        for (double x = 0; x <= a.length_m && clear; x += 1.0)
          for (double d = 0; d <= a.depth_m + 1e-9 && clear; d += std::max(1.0, a.depth_m / 6))
            clear = clearance_m(bare, bare.point_at(a.s_m + x, sign * (half + a.offset_m + d))) >= kAreaClearance_m;
        if (!clear) continue;
        side.take(a.s_m, a.s_m + a.length_m);
        spec_.areas.push_back(a);
        return;
      }
    }
  }

  void zone() {
    const Stretch& st = stretches_[static_cast<std::size_t>(rng_.uniform_int(0, static_cast<int>(stretches_.size()) - 1))];
    SpeedZone z;
    z.s_from_m = round_to(std::max(0.0, st.s0_m - rng_.uniform(5.0, 20.0)), 0.5);
    z.s_to_m = round_to(std::min(lap_m_, st.s1_m + rng_.uniform(0.0, 10.0)), 0.5);
    z.limit_kph = 5.0 * rng_.uniform_int(4, 6);
    if (z.s_to_m > z.s_from_m) spec_.zones.push_back(z);
  }

 private:
  const Stretch& random_stretch(bool straight) {
    std::vector<const Stretch*> pick;
    for (const Stretch& s : stretches_)
      if (s.straight == straight) pick.push_back(&s);
    if (pick.empty()) return stretches_.front();
    return *pick[static_cast<std::size_t>(rng_.uniform_int(0, static_cast<int>(pick.size()) - 1))];
  }

  Rng& rng_;
  TrackSpec& spec_;
  const TrackGenConfig& cfg_;
  std::vector<Stretch> stretches_;
  double lap_m_ = 0.0;
  Occupancy lane_;
  Occupancy left_;
  Occupancy right_;
};

}  // namespace

void TrackGenConfig::validate() const {
  auto bad = [](const char* field, const std::string& why) {
    throw std::invalid_argument(std::string("TrackGenConfig.") + field + ": " + why);
  };
  if (turns_min < 3 || turns_max < turns_min || turns_max > 20) bad("turns_min", "need 3 <= turns_min <= turns_max <= 20");
  if (!(radius_min_m >= lane_width_m / 2) || !(radius_max_m >= radius_min_m)) bad("radius_min_m", "need lane/2 <= min <= max");
  if (angle_min_deg < 5 || angle_max_deg > 180 || angle_max_deg < angle_min_deg || angle_min_deg % 5 || angle_max_deg % 5)
    bad("angle_min_deg", "need multiples of 5 with 5 <= min <= max <= 180");
  if (!(straight_min_m > 0)) bad("straight_min_m", "must be > 0");
  if (!(lap_min_m > 0) || !(lap_max_m >= lap_min_m) || lap_max_m > kMaxLapLength_m) bad("lap_min_m", "need 0 < min <= max <= the loader's bound");
  if (!(lane_width_m >= kMinLaneWidth_m && lane_width_m <= kMaxLaneWidth_m)) bad("lane_width_m", "outside the loader's bounds");
  if (!(lane_width_max_m == 0.0 || (lane_width_max_m >= lane_width_m && lane_width_max_m <= kMaxLaneWidth_m)))
    bad("lane_width_max_m", "need 0 or lane_width_m <= max <= the loader's bound");
  const double widest = std::max(lane_width_m, lane_width_max_m);
  if (!(radius_min_m >= widest / 2)) bad("radius_min_m", "need lane/2 <= min <= max");
  if (!(clear_width_m >= widest) || !(clear_width_m <= 2 * radius_min_m)) bad("clear_width_m", "need lane width <= clear <= 2 * radius_min_m");
  if (!(chicane_shift_min_m > 0) || !(chicane_shift_max_m >= chicane_shift_min_m) || chicane_shift_max_m > kMaxChicaneShift_m)
    bad("chicane_shift_min_m", "need 0 < min <= max <= the loader's bound");
  if (!(chicane_ramp_min_m >= 1.0) || !(chicane_ramp_max_m >= chicane_ramp_min_m) || chicane_ramp_max_m > 16.0)
    bad("chicane_ramp_min_m", "need 1 <= min <= max <= 16 m (each ramp also stays within its chicane: <= length / 2 - 3 m)");
  if (!(chicane_radius_min_m >= 0 && chicane_radius_min_m <= radius_min_m)) bad("chicane_radius_min_m", "need 0 <= it <= radius_min_m");
  if (jerseys_min < 0 || jerseys_max < jerseys_min || jerseys_max > kMaxJerseysPerTrack)
    bad("jerseys_min", "need 0 <= min <= max <= " + std::to_string(kMaxJerseysPerTrack));
  if (max_attempts < 1) bad("max_attempts", "must be >= 1");
}

TrackSpec generate_track(std::uint64_t seed, const TrackGenConfig& config) {
  config.validate();
  TrackGenConfig cfg = config;
  if (config.lane_width_max_m > config.lane_width_m) {
    constexpr std::uint64_t kWidthStream = 0x1a4e'3d7bULL;  // not an attempt index: its own stream
    Rng width(mix_seed(seed, kWidthStream));
    // In 0.1 m steps, as the file writes them (k / 10, not k * 0.1, so it reads back exactly).
    cfg.lane_width_m = std::clamp(std::round(width.uniform(config.lane_width_m, config.lane_width_max_m) * 10.0) / 10.0,
                                  config.lane_width_m, config.lane_width_max_m);
  }
  for (int attempt = 0; attempt < cfg.max_attempts; ++attempt) {
    Rng rng(mix_seed(seed, static_cast<std::uint64_t>(attempt)));
    std::optional<TrackSpec> loop = draw_loop(rng, cfg);
    if (!loop) continue;
    TrackSpec spec = std::move(*loop);
    spec.name = "gen_" + std::to_string(seed);
    spec.source = "generated (seed " + std::to_string(seed) + ")";
    const double u = rng.uniform();
    spec.speed_limit_kph = u < 0.6 ? 40.0 : (u < 0.85 ? 35.0 : 30.0);
    double lap = 0.0;
    for (const Segment& s : spec.segments) lap += s.length_m;
    spec.checkpoints = std::clamp(static_cast<int>(std::lround(lap / 30.0)), 8, 20);
    try {
      FeaturePlacer place(rng, spec, cfg);
      place.chicane();
      if (rng.bernoulli(0.4)) place.chicane();
      place.barrier();
      if (spec.chicanes.empty() || spec.barriers.empty()) continue;  // every track has both
      place.triangle();
      if (rng.bernoulli(0.85)) place.lead_vehicle();
      const Track bare(spec);  // chicanes in: the clearances see the widened asphalt
      const int jerseys = rng.uniform_int(cfg.jerseys_min, cfg.jerseys_max);
      for (int i = 0; i < jerseys; ++i) place.jersey(bare);
      const int grass = rng.uniform_int(1, 3);
      for (int i = 0; i < grass; ++i) place.area(AreaSpec::Kind::Grass, bare);
      if (rng.bernoulli(0.7)) place.area(AreaSpec::Kind::Parking, bare);
      const int zones = rng.uniform_int(0, 2);
      for (int i = 0; i < zones; ++i) place.zone();
      const Track check(spec);  // validate_track_spec() and the geometry, as a file would get
      return spec;
    } catch (const TrackFileError&) {
      continue;
    }
  }
  throw std::runtime_error("track generator: no valid track for seed " + std::to_string(seed) + " in " +
                           std::to_string(cfg.max_attempts) + " attempts");
}

}  // namespace sp::sim
