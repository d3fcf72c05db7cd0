#include "track_sim/track_shape.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <unordered_map>

#include "common/units.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

/// Quintic "smootherstep" taper 0 -> 1 over [0, 1]: C2-continuous, so the driven lane's
/// curvature is continuous too (a raised cosine would make it jump at the ramp ends).
double taper(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}

std::string fmt(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

struct Sample {
  double x_m;
  double y_m;
  double s_m;
  double half_m;  ///< half the asphalt's width here (lane half-width + chicane shift)
  int segment;
};

}  // namespace

ShapePose pose_along(const ShapePose& start, const Segment& seg, double along_m) {
  const double a = std::clamp(along_m, 0.0, seg.length_m);
  ShapePose p = start;
  if (seg.kind == Segment::Kind::Straight || seg.radius_m <= 0.0) {
    p.x_m += a * std::cos(start.heading_rad);
    p.y_m += a * std::sin(start.heading_rad);
    return p;
  }
  const double k = (seg.angle_rad > 0 ? 1.0 : -1.0) / seg.radius_m;
  const double h1 = start.heading_rad + k * a;
  p.x_m += (std::sin(h1) - std::sin(start.heading_rad)) / k;
  p.y_m -= (std::cos(h1) - std::cos(start.heading_rad)) / k;
  p.heading_rad = h1;
  return p;
}

ShapePose segment_end(const ShapePose& start, const Segment& seg) {
  return pose_along(start, seg, seg.length_m);
}

double chicane_offset_m(const std::vector<ChicaneSpec>& chicanes, double s_m) {
  double off = 0.0;
  for (const ChicaneSpec& c : chicanes) {
    const double x = s_m - c.s_m;
    if (x < 0 || x > c.length_m) continue;
    const double in = taper(x / c.ramp_m);
    const double out = taper((c.length_m - x) / c.ramp_m);
    off += c.shift_m * std::min(in, out);
  }
  return off;
}

double chicane_taper_min_radius_m(double shift_m, double ramp_m) {
  if (shift_m == 0.0 || !(ramp_m > 0.0)) return std::numeric_limits<double>::infinity();
  // y = shift * q(u), u = x / ramp, q = 10u^3 - 15u^4 + 6u^5: y' = shift/ramp * 30u^2(1-u)^2,
  // y'' = shift/ramp^2 * 60u(1-u)(1-2u). The curvature peaks inside (0, 1/2) and mirrors in
  // (1/2, 1); 512 samples of the half find it to well under 0.1 % (a smooth single peak).
  double r_min = std::numeric_limits<double>::infinity();
  const double d = std::abs(shift_m);
  for (int i = 1; i < 512; ++i) {
    const double u = 0.5 * i / 512.0;
    const double y1 = d / ramp_m * 30.0 * u * u * (1 - u) * (1 - u);
    const double y2 = d / (ramp_m * ramp_m) * 60.0 * u * (1 - u) * (1 - 2 * u);
    r_min = std::min(r_min, std::pow(1.0 + y1 * y1, 1.5) / y2);
  }
  return r_min;
}

double chicane_ramp_for_radius_m(double shift_m, double ramp_m, double radius_min_m, double up_to_m) {
  while (!(chicane_taper_min_radius_m(shift_m, ramp_m) >= radius_min_m) && ramp_m < up_to_m) ramp_m += 0.5;
  return std::min(ramp_m, up_to_m);
}

void check_closure(const TrackSpec& spec) {
  if (spec.segments.empty()) return;
  const ShapePose start{spec.start_x_m, spec.start_y_m, spec.start_heading_rad};
  ShapePose p = start;
  for (const Segment& seg : spec.segments) p = segment_end(p, seg);
  const double gap = std::hypot(p.x_m - start.x_m, p.y_m - start.y_m);
  const double dh = std::abs(std::remainder(p.heading_rad - start.heading_rad, 2 * kPi));
  if (gap > kClosureTolerance_m || dh > deg_to_rad(kClosureTolerance_deg)) {
    throw TrackFileError(spec.source, spec.segments.back().line, "segments",
                         "segments do not close the loop: the end is " + std::to_string(gap) +
                             " m and " + std::to_string(rad_to_deg(dh)) +
                             " deg away from the start");
  }
}

void check_no_overlap(const TrackSpec& spec) {
  if (spec.segments.empty()) return;
  const double half = spec.lane_width_m / 2;
  std::vector<Sample> samples;
  ShapePose p{spec.start_x_m, spec.start_y_m, spec.start_heading_rad};
  double s0 = 0.0;
  double half_max = half;
  for (std::size_t k = 0; k < spec.segments.size(); ++k) {
    const Segment& seg = spec.segments[k];
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / kShapeStep_m)));
    for (int i = 0; i < n; ++i) {
      const double along = seg.length_m * i / n;
      const ShapePose q = pose_along(p, seg, along);
      const double h = half + std::abs(chicane_offset_m(spec.chicanes, s0 + along));
      half_max = std::max(half_max, h);
      samples.push_back({q.x_m, q.y_m, s0 + along, h, static_cast<int>(k)});
    }
    p = segment_end(p, seg);
    s0 += seg.length_m;
  }
  const double lap = s0;

  // Any two samples closer than 2 * half_max fall into the same or neighbouring cells.
  const double cell = 2 * half_max;
  auto key = [](std::int64_t cx, std::int64_t cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ static_cast<std::uint32_t>(cy);
  };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    const Sample& a = samples[static_cast<std::size_t>(i)];
    const auto cx = static_cast<std::int64_t>(std::floor(a.x_m / cell));
    const auto cy = static_cast<std::int64_t>(std::floor(a.y_m / cell));
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = grid.find(key(cx + dx, cy + dy));
        if (it == grid.end()) continue;
        for (const int j : it->second) {
          const Sample& b = samples[static_cast<std::size_t>(j)];
          const double width = a.half_m + b.half_m;
          const double ds = std::min(a.s_m - b.s_m, lap - (a.s_m - b.s_m));
          if (ds <= kPi * width) continue;  // neighbours along s: a turn brings them close
          const double d = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
          if (d >= width) continue;
          const Segment& sa = spec.segments[static_cast<std::size_t>(a.segment)];
          const Segment& sb = spec.segments[static_cast<std::size_t>(b.segment)];
          throw TrackFileError(
              spec.source, sa.line, "segments[" + std::to_string(a.segment) + "]",
              "the road overlaps itself: at s = " + fmt(a.s_m) + " m its centre is " + fmt(d, 2) +
                  " m from the road at s = " + fmt(b.s_m) + " m (segments[" +
                  std::to_string(b.segment) + "], line " + std::to_string(sb.line) +
                  "); parts of the road more than " + fmt(kPi * width) +
                  " m apart along it must stay at least " + fmt(width, 2) + " m apart");
        }
      }
    }
    grid[key(cx, cy)].push_back(i);
  }
}

}  // namespace sp::sim
