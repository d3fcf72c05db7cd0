// The shape of a track from its spec alone, before any geometry is built: the exact pose at the
// end of each segment, a coarse sampling of the centreline, and the two checks that make a loop a
// road: it closes, and its asphalt never overlaps itself.
//
// Contract: every function is a pure function of the spec. Both checks cost O(lap / step) time
// and memory (the spec's lap length and segment count are bounded by the loader before these
// run) and throw TrackFileError naming the segment at fault. The sampling used here is coarse
// (kShapeStep_m); Track builds the fine centreline once these checks have passed.
#pragma once

#include <vector>

#include "track_sim/track_spec.h"

namespace sp::sim {

struct ShapePose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

/// Sample step of the overlap check (m).
inline constexpr double kShapeStep_m = 0.5;
/// The loop closes when the end of the last segment is this close to the start.
inline constexpr double kClosureTolerance_m = 0.05;
inline constexpr double kClosureTolerance_deg = 0.5;

/// Exact pose after driving `seg` from `start` (arcs as circles, straights as lines).
ShapePose segment_end(const ShapePose& start, const Segment& seg);
/// Pose `along_m` into `seg` (clamped to [0, seg.length_m]).
ShapePose pose_along(const ShapePose& start, const Segment& seg, double along_m);

/// Sideways shift of the driven lane at s (sum over the chicanes' C2 tapers), left positive.
double chicane_offset_m(const std::vector<ChicaneSpec>& chicanes, double s_m);

/// Tightest radius (m) of a lane that a chicane's taper shifts sideways by `shift_m` over
/// `ramp_m` on a straight: min over the taper of (1 + y'^2)^1.5 / |y''| (+inf for no shift).
double chicane_taper_min_radius_m(double shift_m, double ramp_m);
/// The shortest ramp from `ramp_m` on, in 0.5 m steps and at most `up_to_m`, whose taper turns the
/// lane no tighter than `radius_min_m` (`up_to_m` when none within it does).
double chicane_ramp_for_radius_m(double shift_m, double ramp_m, double radius_min_m, double up_to_m);

/// Throws TrackFileError at the last segment's line when the segments do not close the loop.
void check_closure(const TrackSpec& spec);

/// Throws TrackFileError when two parts of the road that are not neighbours along s come
/// closer than their widths: centreline points more than pi * (h_a + h_b) apart along s must be
/// at least h_a + h_b apart, where h is the lane half-width plus the chicane shift at that s.
/// Names the later segment and the earlier segment it runs into.
void check_no_overlap(const TrackSpec& spec);

}  // namespace sp::sim
