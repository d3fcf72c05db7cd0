#include "track_sim/track_writer.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "common/units.h"

namespace sp::sim {
namespace {

std::string n(double v) {
  double r = std::round(v * 1e6) / 1e6;
  if (r == 0.0) r = 0.0;  // no "-0"
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, r);
  return std::string(buf, res.ptr);
}

/// A plain scalar when it is safe, else a double-quoted one.
std::string scalar(const std::string& t) {
  bool plain = !t.empty();
  for (const char c : t)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) plain = false;
  if (plain) return t;
  std::string q = "\"";
  for (const char c : t) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

const char* side(Side s) { return s == Side::Left ? "left" : "right"; }

}  // namespace

std::string track_yaml(const TrackSpec& spec, const std::string& header) {
  std::ostringstream o;
  if (!header.empty()) {
    std::istringstream lines(header);
    for (std::string l; std::getline(lines, l);) o << (l.empty() ? "#" : "# " + l) << "\n";
  }
  o << "name: " << scalar(spec.name) << "\n";
  o << "lane_width_m: " << n(spec.lane_width_m) << "\n";
  o << "speed_limit_kph: " << n(spec.speed_limit_kph) << "\n";
  o << "checkpoints: " << spec.checkpoints << "\n";
  o << "start: {x_m: " << n(spec.start_x_m) << ", y_m: " << n(spec.start_y_m)
    << ", heading_deg: " << n(rad_to_deg(spec.start_heading_rad)) << "}\n\n";
  o << "segments:\n";
  double s = 0.0;
  for (const Segment& seg : spec.segments) {
    if (seg.kind == Segment::Kind::Straight) {
      o << "  - straight: {length_m: " << n(seg.length_m) << "}";
    } else {
      o << "  - arc: {radius_m: " << n(seg.radius_m) << ", angle_deg: " << n(rad_to_deg(seg.angle_rad))
        << "}";
    }
    o << "  # s " << n(std::round(s * 10) / 10) << "\n";
    s += seg.length_m;
  }
  if (!spec.zones.empty()) {
    o << "\nzones:\n";
    for (const SpeedZone& z : spec.zones)
      o << "  - {from_m: " << n(z.s_from_m) << ", to_m: " << n(z.s_to_m) << ", limit_kph: " << n(z.limit_kph)
        << "}\n";
  }
  o << "\nfeatures:\n";
  bool any = false;
  for (const ChicaneSpec& c : spec.chicanes) {
    o << "  - {type: chicane, s_m: " << n(c.s_m) << ", length_m: " << n(c.length_m) << ", shift_m: " << n(c.shift_m)
      << ", ramp_m: " << n(c.ramp_m) << ", cone_spacing_m: " << n(c.cone_spacing_m) << "}\n";
    any = true;
  }
  for (const BarrierSpec& b : spec.barriers) {
    o << "  - type: barrier\n    s_m: " << n(b.s_m) << "\n    stop_gap_m: " << n(b.stop_gap_m)
      << "\n    pivot_side: " << side(b.pivot_side) << "\n    swing_time_s: " << n(b.swing_time_s) << "\n";
    switch (b.policy) {
      case BarrierSpec::Policy::Random:
        o << "    policy: random\n    close_probability: " << n(b.close_probability) << "\n    closed_s: ["
          << n(b.closed_min_s) << ", " << n(b.closed_max_s) << "]\n    trigger_distance_m: "
          << n(b.trigger_distance_m) << "\n";
        break;
      case BarrierSpec::Policy::Schedule:
        o << "    policy: schedule\n";
        break;
      case BarrierSpec::Policy::Open:
        o << "    policy: open\n";
        break;
    }
    if (!b.schedule.empty()) {
      o << "    schedule:\n";
      for (const auto& w : b.schedule)
        o << "      - {close_at_s: " << n(w.close_at_s) << ", open_at_s: " << n(w.open_at_s) << "}\n";
    }
    any = true;
  }
  for (const TriangleSpec& t : spec.triangles) {
    o << "  - {type: triangle, s_m: " << n(t.s_m) << ", lateral_m: " << n(t.lateral_m)
      << ", probability: " << n(t.probability) << ", wait_s: [" << n(t.wait_min_s) << ", " << n(t.wait_max_s)
      << "]}\n";
    any = true;
  }
  for (const JerseySpec& j : spec.jerseys) {
    o << "  - {type: jersey_barriers, s_m: " << n(j.s_m) << ", length_m: " << n(j.length_m)
      << ", side: " << side(j.side) << ", offset_m: " << n(j.offset_m) << "}\n";
    any = true;
  }
  for (const LeadVehicleSpec& l : spec.leads) {
    o << "  - type: lead_vehicle\n    probability: " << n(l.probability) << "\n    start_gap_m: "
      << n(l.start_gap_m) << "\n    speed_kph: [" << n(l.speed_min_kph) << ", " << n(l.speed_max_kph)
      << "]\n    stop_s_m: " << n(l.stop_s_m) << "\n    stop_s: [" << n(l.stop_min_s) << ", "
      << n(l.stop_max_s) << "]\n    leave_s_m: " << n(l.leave_s_m) << "\n";
    any = true;
  }
  for (const AreaSpec& a : spec.areas) {
    o << "  - {type: " << (a.kind == AreaSpec::Kind::Grass ? "grass" : "parking") << ", s_m: " << n(a.s_m)
      << ", length_m: " << n(a.length_m) << ", side: " << side(a.side) << ", offset_m: " << n(a.offset_m)
      << ", depth_m: " << n(a.depth_m) << "}\n";
    any = true;
  }
  if (!any) o << "  []\n";
  return o.str();
}

}  // namespace sp::sim
