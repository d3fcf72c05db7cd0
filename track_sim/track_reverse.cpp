#include "track_sim/track_reverse.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace sp::sim {
namespace {

Side other(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

}  // namespace

TrackSpec reverse_track(const TrackSpec& spec) {
  TrackSpec r = spec;
  double lap = 0.0;
  for (const Segment& s : spec.segments) lap += s.length_m;
  // A point at s maps to lap - s; a stretch [s, s + len) maps to [lap - s - len, lap - s).
  auto point = [&](double s) {
    const double t = lap - s;
    return t >= lap ? t - lap : t;
  };
  auto stretch = [&](double s, double len) {
    const double t = lap - s - len;
    return t < 0 ? t + lap : t;
  };

  r.name = spec.name + "_reversed";
  r.start_heading_rad = std::remainder(spec.start_heading_rad + kPi, 2 * kPi);
  r.segments.assign(spec.segments.rbegin(), spec.segments.rend());
  for (Segment& s : r.segments) s.angle_rad = -s.angle_rad;

  for (SpeedZone& z : r.zones) {
    const double from = z.s_from_m, to = std::min(z.s_to_m, lap);
    z.s_from_m = lap - to;
    z.s_to_m = lap - from;
  }
  for (BarrierSpec& b : r.barriers) {
    b.s_m = point(b.s_m);
    b.pivot_side = other(b.pivot_side);
  }
  for (ChicaneSpec& c : r.chicanes) {
    c.s_m = lap - c.s_m - c.length_m;  // a chicane never crosses the lap's end
    c.shift_m = -c.shift_m;
  }
  for (JerseySpec& j : r.jerseys) {
    j.s_m = stretch(j.s_m, j.length_m);
    j.side = other(j.side);
  }
  for (TriangleSpec& t : r.triangles) {
    t.s_m = point(t.s_m);
    t.lateral_m = -t.lateral_m;
  }
  for (AreaSpec& a : r.areas) {
    a.s_m = stretch(a.s_m, a.length_m);
    a.side = other(a.side);
  }
  for (LeadVehicleSpec& l : r.leads) {
    const double stop = l.stop_s_m >= 0 ? point(l.stop_s_m) : -1.0;
    double leave = l.leave_s_m >= 0 ? point(l.leave_s_m) : -1.0;
    if (leave >= 0 && stop >= 0 && leave <= stop) leave = -1.0;
    l.stop_s_m = stop;
    l.leave_s_m = leave;
  }
  return r;
}

}  // namespace sp::sim
