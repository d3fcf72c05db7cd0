// Swept-path and corridor guard: the check that catches a wrong steering network. It predicts
// the car's footprint forward along the commanded curvature and finds the first arc length at
// which the footprint touches a perceived obstacle or leaves the drivable corridor (lane plus
// margin), so that the supervisor can stop short of it (speed cap, emergency brake inside the
// stop distance) and raise a takeover request.
//
// Frame: the vehicle frame of this tick: x forward, y left, origin at the VehicleState
// reference point, heading +x. Inputs are typed, fixed capacity and carry a validity flag and
// a stamp on the supervisor's clock, like every other input; nothing here allocates.
//
// Contract:
//   - check_path_inputs() is the input watchdog, as a table of rules per input: an input with
//     valid == false is "unavailable" (not checked, no fault) unless it is required (then a
//     fault); an input with valid == true that is stale, future-stamped or malformed is a fault
//     and is not used. The Supervisor makes an input required from its first valid message on,
//     or from the start with PathGuardLimits::{obstacles,corridor}_required.
//   - predict_swept_path() is pure geometry. The prediction is the constant-curvature arc
//     x(s) = sin(k s)/k, y(s) = (1 - cos(k s))/k, heading k s, sampled every sample_step_m from
//     s = 0 to horizon_m (the last sample at horizon_m). At each sample the footprint (a
//     rectangle length x width whose centre is centre_ahead_of_ref_m ahead of the reference
//     point) is tested against each obstacle (touch: rectangle-to-centre distance <= radius +
//     obstacle_clearance_m) and against the corridor (exit: a corner farther than half_width_m
//     from the centreline polyline). The first sample with a conflict is reported; s = 0 means
//     the car is in conflict now.
//   - Recovery (predict_swept_path with a RecoveryModel): when the command's arc conflicts
//     beyond the hold distance (v * hold_s), the fallback's recovery is predicted from the pose
//     reached there: pure pursuit of the corridor's centreline (the point lookahead_m along it
//     from the car's projection, curvature 2 y / d^2 in the car's frame, clamped to
//     +-max_curvature), reached from the command at no more than rate / v per metre,
//     integrated every sample_step_m (midpoint heading). Clear up to the horizon (the corridor
//     narrowed by edge_margin_m; its end counts as clear) makes the conflict `recoverable`
//     (conflict and conflict_s_m stay the command's own). A conflict within the hold distance
//     is never recoverable.
//   - Corridor distance: each corner is measured against the polyline segments within reach
//     of the reference sample's nearest segment (tracked forward along the polyline), not
//     against the whole polyline, so a hairpin's other leg never counts as "inside". The first
//     segment extends backwards and the last forwards as lines; once a corner projects beyond
//     the last point the known corridor ends there (corridor_end_m): the supervisor caps the
//     speed to stop within it, but that is no conflict and no fault.
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "supervisor/faults.h"
#include "supervisor/limits.h"

namespace sp::sup {

inline constexpr int kMaxObstacles = 32;
inline constexpr int kMaxCorridorPoints = 64;

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct ObstacleReport {
  double x_m = 0.0;       ///< centre, vehicle frame
  double y_m = 0.0;
  double radius_m = 0.0;  ///< bounding circle, >= 0
};

/// What perception reports this tick (the simulator: the world's cones, triangles, barriers).
struct PerceivedObstacles {
  bool valid = false;   ///< false: no report (unavailable unless required)
  double stamp_s = 0.0; ///< measurement time, same clock as SupervisorInput::t_s
  int count = 0;        ///< items[0, count) are used; 0 = a valid "nothing seen"
  std::array<ObstacleReport, kMaxObstacles> items{};
};

/// The drivable corridor from the map and localization.
struct LaneCorridor {
  bool valid = false;          ///< false: no corridor (unavailable unless required)
  double stamp_s = 0.0;        ///< localization time, same clock as SupervisorInput::t_s
  double half_width_m = 0.0;   ///< drivable half width about the centreline (lane / 2 + margin)
  int count = 0;               ///< centreline[0, count) are used, >= 2
  /// Lane centre in the vehicle frame, from just behind the car to the horizon, in driving
  /// order, consecutive points (0, max_point_spacing_m] apart (<= 1 m).
  std::array<Point2, kMaxCorridorPoints> centreline{};
};

/// Which inputs the guard may use this tick, and the faults of the input watchdog.
struct PathInputCheck {
  bool obstacles_usable = false;
  bool corridor_usable = false;
  FaultSet faults;  ///< kObstaclesInputInvalid, kCorridorInputInvalid
};

[[nodiscard]] PathInputCheck check_path_inputs(double t_s, const PerceivedObstacles& obstacles,
                                               bool obstacles_required,
                                               const LaneCorridor& corridor,
                                               bool corridor_required,
                                               const PathGuardLimits& limits);

enum class PathConflictKind : std::uint8_t { kNone, kObstacle, kCorridorExit };

[[nodiscard]] const char* path_conflict_name(PathConflictKind k);

struct SweptPath {
  double curvature_1pm = 0.0;   ///< the curvature predicted along
  double horizon_m = 0.0;       ///< arc length scanned
  PathConflictKind conflict = PathConflictKind::kNone;
  double conflict_s_m = std::numeric_limits<double>::infinity();  ///< first conflict (+inf: none)
  int obstacle_index = -1;      ///< the obstacle touched (kObstacle)
  double corridor_end_m = std::numeric_limits<double>::infinity();  ///< known corridor ends (+inf: beyond the horizon)
  bool obstacles_checked = false;
  bool corridor_checked = false;
  /// The conflict is recoverable (a RecoveryModel was given and the recovery stays clear).
  bool recoverable = false;
  double recovery_curvature_1pm = 0.0;  ///< the recovery's curvature at its end (when recoverable)
};

/// How the lateral fallback would recover from the command (PathGuardLimits::recovery_*).
struct RecoveryModel {
  double speed_mps = 0.0;          ///< the car's speed (the hold distance and the rate per metre)
  double max_curvature_1pm = 0.0;  ///< the recovery's curvature stays within +-this
  double hold_s = 0.2;
  double rate_1pmps = 0.25;
  double lookahead_m = 6.0;        ///< the fallback's pure-pursuit lookahead
  double edge_margin_m = 0.5;      ///< the recovery keeps the footprint this far inside the corridor
};

/// The fallback's recovery at speed v (PathGuardLimits::recovery_*): its curvature within the
/// limiter's bound at v and `command_limit_1pm` (the supervisor's clamp), its lookahead the
/// follower's at v.
[[nodiscard]] RecoveryModel recovery_model(const PathGuardLimits& limits, double speed_mps,
                                           double command_limit_1pm);

/// nullptr for an input the guard may not use. A non-finite curvature or horizon checks s = 0
/// only (the car as it stands). `recovery`: nullptr = no recovery is modelled (no fallback).
[[nodiscard]] SweptPath predict_swept_path(double curvature_1pm, double horizon_m,
                                           const PerceivedObstacles* obstacles,
                                           const LaneCorridor* corridor,
                                           const PathGuardLimits& limits,
                                           const RecoveryModel* recovery = nullptr);

/// Signed offset of the vehicle frame's origin from the corridor's centreline (left positive):
/// the distance to the nearest segment, signed by the side of that segment it lies on. NaN for
/// a corridor with fewer than 2 points. Pure geometry; the caller checks usability.
[[nodiscard]] double corridor_offset_m(const LaneCorridor& corridor);

}  // namespace sp::sup
