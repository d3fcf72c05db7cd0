#include "track_sim/track_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "common/units.h"
#include "track_sim/track_shape.h"

namespace sp::sim {

TrackFileError::TrackFileError(const std::string& file, int line, const std::string& field,
                               const std::string& reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + field + ": " + reason),
      file_(file),
      line_(line),
      field_(field) {}

namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

/// A token quoted for a message, cut to 40 characters (a file may hold a 256 KiB token).
std::string quoted(const std::string& token) {
  constexpr std::size_t kMax = 40;
  return "'" + (token.size() <= kMax ? token : token.substr(0, kMax) + "...") + "'";
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// Reads typed fields of one YAML map, remembering which keys were consumed so that unknown
// keys (typos) are reported instead of ignored.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const std::string& file)
      : node_(node), path_(std::move(path)), file_(file) {
    if (!node.IsMap()) fail(node, path_, "expected a mapping");
    // yaml-cpp keeps both entries of a repeated key and node[key] returns the first: refuse it.
    std::map<std::string, int> first_line;
    for (const auto& kv : node_) {
      const std::string k = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
      const auto [it, fresh] = first_line.emplace(k, line_of(kv.first));
      if (!fresh)
        fail(kv.first, field(k), "duplicate key (first given at line " +
                                     std::to_string(it->second) + ")");
    }
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& field,
                         const std::string& why) const {
    throw TrackFileError(file_, line_of(n), field, why);
  }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  int line() const { return line_of(node_); }
  std::string field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  double number(const std::string& key, std::optional<double> fallback = std::nullopt) {
    seen_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) {
      if (fallback) return *fallback;
      fail(node_, field(key), "required field is missing");
    }
    if (!n.IsScalar()) fail(n, field(key), "expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, field(key), "must be finite");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, field(key), "expected a number, got " + quoted(n.Scalar()));
    }
  }

  /// A whole number in [lo, hi]: "8.0", "8.5", "1e3" and out-of-range values are refused.
  int integer(const std::string& key, int fallback, int lo, int hi) {
    seen_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) return fallback;
    if (!n.IsScalar()) fail(n, field(key), "expected an integer");
    const std::string& t = n.Scalar();
    const char* b = t.data();
    const char* e = t.data() + t.size();
    if (b != e && *b == '+') ++b;
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec == std::errc::result_out_of_range)
      fail(n, field(key), "integer " + quoted(t) + " overflows (must be in [" +
                              std::to_string(lo) + ", " + std::to_string(hi) + "])");
    if (ec != std::errc() || ptr != e || b == e)
      fail(n, field(key), "expected an integer, got " + quoted(t));
    if (v < lo || v > hi)
      fail(n, field(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                              "], got " + std::to_string(v));
    return static_cast<int>(v);
  }

  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt) {
    seen_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) {
      if (fallback) return *fallback;
      fail(node_, field(key), "required field is missing");
    }
    if (!n.IsScalar()) fail(n, field(key), "expected a string");
    return n.Scalar();
  }

  Side side(const std::string& key, Side fallback) {
    if (!has(key)) {
      seen_.insert(key);
      return fallback;
    }
    const std::string v = text(key);
    if (v == "left") return Side::Left;
    if (v == "right") return Side::Right;
    fail(node_[key], field(key), "expected 'left' or 'right', got " + quoted(v));
  }

  /// Two-element [lo, hi] range.
  std::pair<double, double> range(const std::string& key, std::pair<double, double> fallback) {
    seen_.insert(key);
    const YAML::Node n = node_[key];
    if (!n) return fallback;
    if (!n.IsSequence() || n.size() != 2) fail(n, field(key), "expected [min, max]");
    double lo = 0, hi = 0;
    try {
      lo = n[0].as<double>();
      hi = n[1].as<double>();
    } catch (const YAML::Exception&) {
      fail(n, field(key), "expected two numbers");
    }
    if (!(lo <= hi)) fail(n, field(key), "min must be <= max");
    return {lo, hi};
  }

  YAML::Node child(const std::string& key) {
    seen_.insert(key);
    return node_[key];
  }

  /// Fails on the first key not in `known` (called before parsing, so that a typo is
  /// reported as itself rather than as the required field it misspells).
  void only(std::initializer_list<const char*> known) const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (std::none_of(known.begin(), known.end(), [&](const char* x) { return k == x; }))
        fail(kv.first, field(k), "unknown field");
    }
  }

  void reject_unknown() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!seen_.count(k)) fail(kv.first, field(k), "unknown field");
    }
  }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> seen_;
};

double positive(MapReader& r, const std::string& key, std::optional<double> fallback = {}) {
  const double v = r.number(key, fallback);
  if (!(v > 0)) r.fail(r.child(key) ? r.child(key) : YAML::Node(), r.field(key), "must be > 0");
  return v;
}

/// Refuses a list longer than `max` before any of its items is read.
void bound_count(const YAML::Node& seq, std::size_t max, const std::string& field,
                 const std::string& file) {
  if (seq.size() > max)
    throw TrackFileError(file, line_of(seq), field,
                         std::to_string(seq.size()) + " items, at most " + std::to_string(max));
}

void parse_segments(const YAML::Node& seq, TrackSpec& spec) {
  if (!seq || !seq.IsSequence() || seq.size() == 0)
    throw TrackFileError(spec.source, seq ? line_of(seq) : 1, "segments",
                         "expected a non-empty list of straight/arc segments");
  bound_count(seq, kMaxSegments, "segments", spec.source);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string path = "segments[" + std::to_string(i) + "]";
    MapReader item(seq[i], path, spec.source);
    Segment seg;
    seg.line = item.line();
    if (item.has("straight")) {
      MapReader r(item.child("straight"), path + ".straight", spec.source);
      seg.kind = Segment::Kind::Straight;
      seg.length_m = positive(r, "length_m");
      r.reject_unknown();
    } else if (item.has("arc")) {
      MapReader r(item.child("arc"), path + ".arc", spec.source);
      seg.kind = Segment::Kind::Arc;
      seg.radius_m = positive(r, "radius_m");
      seg.angle_rad = deg_to_rad(r.number("angle_deg"));
      if (seg.angle_rad == 0.0) r.fail(r.child("angle_deg"), r.field("angle_deg"), "must be != 0");
      seg.length_m = seg.radius_m * std::abs(seg.angle_rad);
      r.reject_unknown();
    } else {
      item.fail(seq[i], path, "expected 'straight' or 'arc'");
    }
    item.reject_unknown();
    spec.segments.push_back(seg);
  }
}

void parse_feature(const YAML::Node& node, const std::string& path, TrackSpec& spec) {
  MapReader r(node, path, spec.source);
  const std::string type = r.text("type");
  if (type == "barrier") {
    BarrierSpec b;
    b.line = r.line();
    b.s_m = r.number("s_m");
    b.stop_gap_m = positive(r, "stop_gap_m", b.stop_gap_m);
    b.pivot_side = r.side("pivot_side", b.pivot_side);
    b.swing_time_s = positive(r, "swing_time_s", b.swing_time_s);
    const std::string policy = r.text("policy", "random");
    if (policy == "random") {
      b.policy = BarrierSpec::Policy::Random;
    } else if (policy == "schedule") {
      b.policy = BarrierSpec::Policy::Schedule;
    } else if (policy == "open") {
      b.policy = BarrierSpec::Policy::Open;
    } else {
      r.fail(r.child("policy"), r.field("policy"),
             "expected 'random', 'schedule' or 'open', got " + quoted(policy));
    }
    b.close_probability = r.number("close_probability", b.close_probability);
    if (b.close_probability < 0 || b.close_probability > 1)
      r.fail(r.child("close_probability"), r.field("close_probability"), "must be in [0, 1]");
    std::tie(b.closed_min_s, b.closed_max_s) =
        r.range("closed_s", {b.closed_min_s, b.closed_max_s});
    b.trigger_distance_m = positive(r, "trigger_distance_m", b.trigger_distance_m);
    const YAML::Node sched = r.child("schedule");
    if (sched) {
      if (!sched.IsSequence()) r.fail(sched, r.field("schedule"), "expected a list");
      bound_count(sched, kMaxScheduleWindows, r.field("schedule"), spec.source);
      for (std::size_t i = 0; i < sched.size(); ++i) {
        MapReader w(sched[i], r.field("schedule[" + std::to_string(i) + "]"), spec.source);
        BarrierSpec::Window win;
        win.close_at_s = w.number("close_at_s");
        win.open_at_s = w.number("open_at_s");
        if (!(win.open_at_s > win.close_at_s))
          w.fail(sched[i], w.field("open_at_s"), "must be after close_at_s");
        w.reject_unknown();
        b.schedule.push_back(win);
      }
    }
    if (b.policy == BarrierSpec::Policy::Schedule && b.schedule.empty())
      r.fail(node, r.field("schedule"), "policy 'schedule' needs a non-empty schedule");
    spec.barriers.push_back(b);
  } else if (type == "chicane") {
    ChicaneSpec c;
    c.line = r.line();
    c.s_m = r.number("s_m");
    c.length_m = positive(r, "length_m", c.length_m);
    c.shift_m = r.number("shift_m", c.shift_m);
    c.ramp_m = positive(r, "ramp_m", c.ramp_m);
    c.cone_spacing_m = positive(r, "cone_spacing_m", c.cone_spacing_m);
    if (2 * c.ramp_m > c.length_m)
      r.fail(node, r.field("ramp_m"), "two ramps must fit in length_m");
    spec.chicanes.push_back(c);
  } else if (type == "jersey_barriers") {
    JerseySpec j;
    j.line = r.line();
    j.s_m = r.number("s_m");
    j.length_m = positive(r, "length_m", j.length_m);
    j.side = r.side("side", j.side);
    j.offset_m = r.number("offset_m", j.offset_m);
    spec.jerseys.push_back(j);
  } else if (type == "triangle") {
    TriangleSpec t;
    t.line = r.line();
    t.s_m = r.number("s_m");
    t.lateral_m = r.number("lateral_m", t.lateral_m);
    t.probability = r.number("probability", t.probability);
    if (t.probability < 0 || t.probability > 1)
      r.fail(r.child("probability"), r.field("probability"), "must be in [0, 1]");
    std::tie(t.wait_min_s, t.wait_max_s) = r.range("wait_s", {t.wait_min_s, t.wait_max_s});
    spec.triangles.push_back(t);
  } else if (type == "lead_vehicle") {
    LeadVehicleSpec l;
    l.line = r.line();
    l.probability = r.number("probability", l.probability);
    if (l.probability < 0 || l.probability > 1)
      r.fail(r.child("probability"), r.field("probability"), "must be in [0, 1]");
    l.start_gap_m = positive(r, "start_gap_m", l.start_gap_m);
    std::tie(l.speed_min_kph, l.speed_max_kph) =
        r.range("speed_kph", {l.speed_min_kph, l.speed_max_kph});
    if (!(l.speed_min_kph > 0)) r.fail(r.child("speed_kph"), r.field("speed_kph"), "must be > 0");
    l.stop_s_m = r.number("stop_s_m", l.stop_s_m);
    std::tie(l.stop_min_s, l.stop_max_s) = r.range("stop_s", {l.stop_min_s, l.stop_max_s});
    l.leave_s_m = r.number("leave_s_m", l.leave_s_m);
    spec.leads.push_back(l);
  } else if (type == "grass" || type == "parking") {
    AreaSpec a;
    a.line = r.line();
    a.kind = type == "grass" ? AreaSpec::Kind::Grass : AreaSpec::Kind::Parking;
    a.s_m = r.number("s_m");
    a.length_m = positive(r, "length_m", a.length_m);
    a.side = r.side("side", a.side);
    a.offset_m = r.number("offset_m", a.offset_m);
    a.depth_m = positive(r, "depth_m", a.depth_m);
    spec.areas.push_back(a);
  } else {
    r.fail(r.child("type"), r.field("type"),
           "unknown feature type " + quoted(type) +
               " (barrier, chicane, jersey_barriers, triangle, lead_vehicle, grass, parking)");
  }
  r.reject_unknown();
}

}  // namespace

TrackSpec parse_track_spec(const std::string& yaml_text, const std::string& source_name) {
  if (yaml_text.size() > kMaxFileBytes)
    throw TrackFileError(source_name, 0, "<file>",
                         std::to_string(yaml_text.size()) + " bytes, at most " +
                             std::to_string(kMaxFileBytes)+ " (256 KiB)");
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw TrackFileError(source_name, e.mark.line + 1, "<yaml>", e.msg);
  }
  TrackSpec spec;
  spec.source = source_name;
  if (!root || root.IsNull()) throw TrackFileError(source_name, 1, "<root>", "file is empty");
  MapReader r(root, "", spec.source);
  r.only({"name", "lane_width_m", "speed_limit_kph", "checkpoints", "start", "segments", "zones",
          "features"});
  spec.name = r.text("name");
  spec.lane_width_m = positive(r, "lane_width_m", spec.lane_width_m);
  if (spec.lane_width_m < kMinLaneWidth_m || spec.lane_width_m > kMaxLaneWidth_m)
    r.fail(r.child("lane_width_m"), "lane_width_m",
           "must be in [" + num(kMinLaneWidth_m) + ", " + num(kMaxLaneWidth_m) + "] m");
  spec.speed_limit_kph = positive(r, "speed_limit_kph", spec.speed_limit_kph);
  if (spec.speed_limit_kph >= 60.0)
    r.fail(r.child("speed_limit_kph"), "speed_limit_kph", "must be < 60 kph (urban speeds only)");
  spec.checkpoints = r.integer("checkpoints", spec.checkpoints, 2, kMaxCheckpoints);
  if (const YAML::Node start = r.child("start")) {
    MapReader s(start, "start", spec.source);
    spec.start_x_m = s.number("x_m", 0.0);
    spec.start_y_m = s.number("y_m", 0.0);
    spec.start_heading_rad = deg_to_rad(s.number("heading_deg", 0.0));
    for (const char* k : {"x_m", "y_m"})
      if (std::abs(s.number(k, 0.0)) > kMaxStartCoordinate_m)
        s.fail(s.child(k), s.field(k), "must be within +-" + num(kMaxStartCoordinate_m) + " m");
    s.reject_unknown();
  }
  parse_segments(r.child("segments"), spec);
  if (const YAML::Node zones = r.child("zones")) {
    if (!zones.IsSequence()) r.fail(zones, "zones", "expected a list");
    bound_count(zones, kMaxZones, "zones", spec.source);
    for (std::size_t i = 0; i < zones.size(); ++i) {
      MapReader z(zones[i], "zones[" + std::to_string(i) + "]", spec.source);
      SpeedZone zone;
      zone.line = z.line();
      zone.s_from_m = z.number("from_m");
      zone.s_to_m = z.number("to_m");
      zone.limit_kph = positive(z, "limit_kph");
      if (!(zone.s_to_m > zone.s_from_m)) z.fail(zones[i], z.field("to_m"), "must be > from_m");
      z.reject_unknown();
      spec.zones.push_back(zone);
    }
  }
  if (const YAML::Node feats = r.child("features")) {
    if (!feats.IsSequence()) r.fail(feats, "features", "expected a list");
    bound_count(feats, kMaxFeatures, "features", spec.source);
    for (std::size_t i = 0; i < feats.size(); ++i)
      parse_feature(feats[i], "features[" + std::to_string(i) + "]", spec);
  }
  r.reject_unknown();
  validate_track_spec(spec);
  return spec;
}

TrackSpec load_track_spec(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TrackFileError(path, 0, "<file>", "cannot open file");
  // Read at most one byte past the bound, so that /dev/zero or a huge file is refused at once.
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw TrackFileError(path, 0, "<file>", "cannot read file");
  if (text.size() > kMaxFileBytes)
    throw TrackFileError(path, 0, "<file>",
                         "larger than " + std::to_string(kMaxFileBytes) + " bytes (256 KiB)");
  return parse_track_spec(text, path);
}

void validate_track_spec(const TrackSpec& spec) {
  const std::string& file = spec.source;
  auto fail = [&](int line, const std::string& field, const std::string& why) {
    throw TrackFileError(file, line, field, why);
  };
  auto within = [&](double v, double lo, double hi, int line, const std::string& field) {
    if (!(v >= lo && v <= hi))
      fail(line, field, "must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
  };
  auto count = [&](std::size_t n, std::size_t max, const std::string& what) {
    if (n > max)
      fail(1, "features", std::to_string(n) + " " + what + ", at most " + std::to_string(max));
  };

  // Top level and counts: nothing below allocates more than these allow.
  within(spec.lane_width_m, kMinLaneWidth_m, kMaxLaneWidth_m, 1, "lane_width_m");
  if (spec.checkpoints < 2 || spec.checkpoints > kMaxCheckpoints)
    fail(1, "checkpoints", "must be in [2, " + std::to_string(kMaxCheckpoints) + "]");
  within(spec.start_x_m, -kMaxStartCoordinate_m, kMaxStartCoordinate_m, 1, "start.x_m");
  within(spec.start_y_m, -kMaxStartCoordinate_m, kMaxStartCoordinate_m, 1, "start.y_m");
  if (!std::isfinite(spec.start_heading_rad)) fail(1, "start.heading_deg", "must be finite");
  if (spec.segments.empty()) fail(1, "segments", "expected a non-empty list of straight/arc segments");
  if (spec.segments.size() > kMaxSegments)
    fail(spec.segments[kMaxSegments].line, "segments",
         std::to_string(spec.segments.size()) + " segments, at most " + std::to_string(kMaxSegments));
  count(spec.zones.size(), kMaxZones, "speed zones");
  count(spec.barriers.size(), kMaxBarriers, "barriers");
  count(spec.chicanes.size(), kMaxChicanes, "chicanes");
  count(spec.jerseys.size(), kMaxJerseyRuns, "jersey barrier runs");
  count(spec.triangles.size(), kMaxTriangles, "triangles");
  count(spec.leads.size(), kMaxLeadVehicles, "lead vehicles");
  count(spec.areas.size(), kMaxAreas, "areas");

  // Segments: bounded one by one and summed, so the lap length is known before any geometry.
  const double half = spec.lane_width_m / 2;
  double length = 0.0;
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const Segment& seg = spec.segments[i];
    const std::string f = "segments[" + std::to_string(i) + "]";
    if (seg.kind == Segment::Kind::Straight) {
      if (!(seg.length_m > 0)) fail(seg.line, f + ".straight.length_m", "must be > 0");
      within(seg.length_m, 0.0, kMaxStraight_m, seg.line, f + ".straight.length_m");
    } else {
      if (!(seg.radius_m >= half))
        fail(seg.line, f + ".arc.radius_m",
             "turn radius " + num(seg.radius_m) + " m is below the lane half-width " + num(half) +
                 " m (the inner edge would cross itself)");
      within(seg.radius_m, half, kMaxRadius_m, seg.line, f + ".arc.radius_m");
      const double deg = std::abs(rad_to_deg(seg.angle_rad));
      if (!(deg > 0)) fail(seg.line, f + ".arc.angle_deg", "must be != 0");
      within(deg, 0.0, kMaxArcAngle_deg, seg.line, f + ".arc.angle_deg (magnitude)");
      if (!(std::abs(seg.length_m - seg.radius_m * std::abs(seg.angle_rad)) <= 1e-6 * seg.length_m + 1e-9))
        fail(seg.line, f + ".arc", "length_m must be radius_m * |angle|");
    }
    length += seg.length_m;
    if (length > kMaxLapLength_m)
      fail(seg.line, f, "the lap reaches " + num(length) + " m here, at most " +
                            num(kMaxLapLength_m) + " m");
  }
  check_closure(spec);

  auto on_lap = [&](double s_m, const std::string& field, int line) {
    if (!(s_m >= 0 && s_m < length))
      throw TrackFileError(spec.source, line, field,
                           "s_m " + std::to_string(s_m) + " is outside the lap [0, " +
                               std::to_string(length) + ")");
  };
  auto feature_length = [&](double v, int line, const std::string& field) {
    if (!(v > 0)) fail(line, field, "must be > 0");
    const double max = std::min(kMaxFeatureLength_m, length);
    if (!(v <= max))
      fail(line, field, num(v) + " m is longer than " +
                            (max == length ? "the lap (" + num(length) + " m)"
                                           : num(kMaxFeatureLength_m) + " m"));
  };

  for (const auto& b : spec.barriers) {
    on_lap(b.s_m, "barrier.s_m", b.line);
    within(b.stop_gap_m, 0.0, kMaxDistance_m, b.line, "barrier.stop_gap_m");
    within(b.trigger_distance_m, 0.0, kMaxDistance_m, b.line, "barrier.trigger_distance_m");
    within(b.swing_time_s, 0.0, kMaxDuration_s, b.line, "barrier.swing_time_s");
    within(b.closed_min_s, 0.0, kMaxDuration_s, b.line, "barrier.closed_s");
    within(b.closed_max_s, b.closed_min_s, kMaxDuration_s, b.line, "barrier.closed_s");
    if (b.schedule.size() > kMaxScheduleWindows)
      fail(b.line, "barrier.schedule", "at most " + std::to_string(kMaxScheduleWindows) + " windows");
    for (const auto& w : b.schedule) {
      within(w.close_at_s, 0.0, kMaxScheduleTime_s, b.line, "barrier.schedule.close_at_s");
      within(w.open_at_s, w.close_at_s, kMaxScheduleTime_s, b.line, "barrier.schedule.open_at_s");
    }
  }
  std::size_t cones = 0;
  for (std::size_t i = 0; i < spec.chicanes.size(); ++i) {
    const ChicaneSpec& c = spec.chicanes[i];
    on_lap(c.s_m, "chicane.s_m", c.line);
    feature_length(c.length_m, c.line, "chicane.length_m");
    if (c.s_m + c.length_m > length)
      fail(c.line, "chicane.length_m",
           "the chicane would cross the start line: it ends at s " + num(c.s_m + c.length_m) +
               " m, the lap is " + num(length) + " m (at most " + num(length - c.s_m) +
               " m from s_m " + num(c.s_m) + ")");
    within(std::abs(c.shift_m), 0.0, kMaxChicaneShift_m, c.line, "chicane.shift_m (magnitude)");
    if (!(c.ramp_m > 0) || 2 * c.ramp_m > c.length_m)
      fail(c.line, "chicane.ramp_m", "must be > 0, and two ramps must fit in length_m");
    // A taper turns the lane like an arc does, and is held to the arcs' rule.
    if (const double r = chicane_taper_min_radius_m(c.shift_m, c.ramp_m); !(r >= half)) {
      const double need = chicane_ramp_for_radius_m(c.shift_m, c.ramp_m, half, c.length_m);
      fail(c.line, "chicane.ramp_m",
           "the taper turns the lane at a radius of " + num(r) + " m, below the lane half-width " +
               num(half) + " m (the inner edge would cross itself); a " + num(std::abs(c.shift_m)) +
               " m shift needs ramp_m >= " + num(need) + " m");
    }
    if (!(c.cone_spacing_m >= kMinConeSpacing_m))
      fail(c.line, "chicane.cone_spacing_m",
           "must be >= " + num(kMinConeSpacing_m) + " m, got " + num(c.cone_spacing_m));
    cones += static_cast<std::size_t>(c.length_m / c.cone_spacing_m) + 1;
    if (cones > kMaxCones)
      fail(c.line, "chicane.cone_spacing_m",
           "the chicanes would place more than " + std::to_string(kMaxCones) + " cones");
    for (std::size_t k = 0; k < i; ++k) {
      const ChicaneSpec& o = spec.chicanes[k];
      if (c.s_m < o.s_m + o.length_m && o.s_m < c.s_m + c.length_m)
        fail(c.line, "chicane.s_m",
             "overlaps the chicane at line " + std::to_string(o.line) + " (chicanes must not overlap)");
    }
  }
  for (const auto& t : spec.triangles) {
    on_lap(t.s_m, "triangle.s_m", t.line);
    within(t.lateral_m, -spec.lane_width_m, spec.lane_width_m, t.line, "triangle.lateral_m");
    within(t.wait_min_s, 0.0, kMaxDuration_s, t.line, "triangle.wait_s");
    within(t.wait_max_s, t.wait_min_s, kMaxDuration_s, t.line, "triangle.wait_s");
  }
  for (const auto& z : spec.zones) on_lap(z.s_from_m, "zones.from_m", z.line);
  double area_total = 0.0;
  for (const auto& a : spec.areas) {
    on_lap(a.s_m, "area.s_m", a.line);
    feature_length(a.length_m, a.line, "area.length_m");
    within(a.offset_m, 0.0, kMaxSideOffset_m, a.line, "area.offset_m");
    within(a.depth_m, 0.0, kMaxSideOffset_m, a.line, "area.depth_m");
    if (!(a.depth_m > 0)) fail(a.line, "area.depth_m", "must be > 0");
    area_total += a.length_m;
  }
  double jersey_total = 0.0;
  for (const auto& j : spec.jerseys) {
    on_lap(j.s_m, "jersey_barriers.s_m", j.line);
    feature_length(j.length_m, j.line, "jersey_barriers.length_m");
    within(j.offset_m, 0.0, kMaxSideOffset_m, j.line, "jersey_barriers.offset_m");
    jersey_total += j.length_m;
  }
  if (area_total > kMaxFeatureTotal_m)
    fail(spec.areas.back().line, "area.length_m", "the areas' lengths sum to more than " +
                                                      num(kMaxFeatureTotal_m) + " m");
  if (jersey_total > kMaxFeatureTotal_m)
    fail(spec.jerseys.back().line, "jersey_barriers.length_m",
         "the jersey runs' lengths sum to more than " + num(kMaxFeatureTotal_m) + " m");
  for (const auto& l : spec.leads) {
    if (l.stop_s_m >= length) on_lap(l.stop_s_m, "lead_vehicle.stop_s_m", l.line);
    if (l.leave_s_m >= length) on_lap(l.leave_s_m, "lead_vehicle.leave_s_m", l.line);
    within(l.start_gap_m, 0.0, std::min(kMaxDistance_m, length), l.line, "lead_vehicle.start_gap_m");
    within(l.speed_min_kph, 0.0, 60.0, l.line, "lead_vehicle.speed_kph");
    within(l.speed_max_kph, l.speed_min_kph, 60.0, l.line, "lead_vehicle.speed_kph");
    within(l.stop_min_s, 0.0, kMaxDuration_s, l.line, "lead_vehicle.stop_s");
    within(l.stop_max_s, l.stop_min_s, kMaxDuration_s, l.line, "lead_vehicle.stop_s");
  }
  check_no_overlap(spec);
}

}  // namespace sp::sim
