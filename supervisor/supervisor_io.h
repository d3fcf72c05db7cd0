// What the supervisor reads and decides each physics tick.
//
// SupervisorInput is built so that a test harness injects every fault by changing fields only:
//   camera freeze      -> frame.content_hash repeated on new sequence numbers
//   frame drop / stall -> frame.sequence / stamp_s stop advancing
//   50% frame rate     -> new frames every other camera period
//   NaN burst          -> nets.target_speed_mps / curvature_1pm = NaN
//   latency spike      -> nets.*_stamp_s older than t_s by more than late_s
//   message loss       -> bus.vehicle_msg_age_s grows
//   bad counters       -> bus.counter_errors_total / checksum_errors_total increase
//   heartbeat loss     -> bus.heartbeat_age_s grows
//   speed disagreement -> second_speed_mps far from vehicle.speed_mps
//   obstacle           -> obstacle_distance_m below the stop distance
//   wrong steering     -> nets.curvature_1pm steering the footprint out of corridor / into
//                         obstacles (swept-path guard); corridor / obstacles invalid or stale
//   endless standstill -> a hold cause (obstacle, cap 0, net target 0) that never clears
//   operator override  -> op.* fields
//
// SupervisorDecision is what the app wires to the controllers, the HUD and the run log; the
// final actuator command always goes through Supervisor::gate().
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "common/vehicle_state.h"
#include "supervisor/bus_watchdog.h"
#include "supervisor/camera_watchdog.h"
#include "supervisor/events.h"
#include "supervisor/faults.h"
#include "supervisor/minimal_risk_profile.h"
#include "supervisor/network_watchdog.h"
#include "supervisor/path_guard.h"
#include "supervisor/speed_caps.h"
#include "supervisor/stop_distance.h"
#include "supervisor/takeover_state_machine.h"

namespace sp::sup {

inline constexpr double kNoObstacle_m = std::numeric_limits<double>::infinity();
inline constexpr double kNoZoneCap_mps = std::numeric_limits<double>::infinity();

struct OperatorInput {
  bool engage = false;           ///< engage button (level; its rising edge requests engage)
  bool cancel = false;           ///< cancel button
  bool brake_pressed = false;
  bool gas_pressed = false;
  double steer_torque_nm = 0.0;  ///< driver torque on the wheel (sign irrelevant here)
};

struct SupervisorInput {
  double t_s = 0.0;                            ///< injected clock, strictly increasing
  double dt_s = 0.01;                          ///< time since the previous step
  VehicleState vehicle;                        ///< primary state (CAN rx / sim)
  double second_speed_mps = 0.0;               ///< independent speed source
  NetworkOutputs nets;                         ///< latest network outputs with stamps
  FrameMeta frame;                             ///< newest camera frame's metadata
  double obstacle_distance_m = kNoObstacle_m;  ///< nearest obstacle in the path (+inf: none)
  double zone_speed_cap_mps = kNoZoneCap_mps;  ///< track-zone limit (+inf: none)
  double path_curvature_1pm = 0.0;             ///< the binding curve ahead (binding_curvature_ahead)
  double path_curvature_distance_m = 0.0;      ///< ... and how far ahead it is (0: under the car)
  /// The curvature the lateral fallback steers by (the runtime's map-path follower at the
  /// localised pose; NaN: none, the held network curvature is kept). See LateralSource: the
  /// decision's curvature and the swept-path guard's prediction follow it when it is in use.
  double fallback_curvature_1pm = std::numeric_limits<double>::quiet_NaN();
  OperatorInput op;
  BusHealth bus;
  /// Swept-path guard inputs (path_guard.h), vehicle frame of this tick. valid == false and
  /// never valid before: unavailable (not checked); see PathGuardLimits::*_required.
  PerceivedObstacles obstacles;
  LaneCorridor corridor;
};

/// What the decision's curvature comes from.
///   kNetwork   LateralNet's output (held at its last valid value, clamped)
///   kFallback  the lateral fallback (SupervisorInput::fallback_curvature_1pm, clamped): while a
///              camera or LateralNet fault is active, and from a steering conflict of the
///              swept-path guard on (the network steered the footprint out of the corridor or
///              into an obstacle, or lane_tracking_error) until the system disengages: a
///              network that steered wrong once
///              is not handed the wheel back during the takeover request or the stop.
/// Without a fallback (NaN) the source stays kNetwork and the guard's caps stop the car.
enum class LateralSource : std::uint8_t { kNetwork, kFallback };

[[nodiscard]] const char* lateral_source_name(LateralSource s);

struct AccelInterval {
  double min_mps2 = 0.0;
  double max_mps2 = 0.0;
};

struct SupervisorDecision {
  double t_s = 0.0;
  State state = State::kDisengaged;
  bool engaged = false;              ///< Engaged or Overriding: normal operation
  bool active = false;               ///< the system controls at least one axis (not Disengaged)
  bool longitudinal_active = false;  ///< gate() forwards an acceleration
  bool lateral_active = false;       ///< gate() forwards a curvature
  bool takeover_request = false;     ///< audible/visual request (SoftDisabling, MinimalRiskStop)
  double target_speed_mps = 0.0;     ///< network target held if invalid, then capped; finite
  double target_curvature_1pm = 0.0; ///< from lateral_source (network held if invalid), clamped; finite
  LateralSource lateral_source = LateralSource::kNetwork;
  double tracking_offset_m = 0.0;    ///< filtered offset from the lane centre (LaneTrackingLimits)
  double sustained_offset_m = 0.0;   ///< the offset averaged over distance (LaneTrackingLimits)
  SpeedCaps caps;
  StopDistanceCheck stop;            ///< against min(obstacle_distance_m, path.conflict_s_m)
  SweptPath path;                    ///< the swept-path guard's prediction this tick
  double standing_engaged_s = 0.0;   ///< liveness timer: time standing engaged so far
  MrmKind mrm_kind = MrmKind::kSoft; ///< profile of the minimal-risk stop (in MinimalRiskStop)
  AccelInterval accel;                       ///< allowed command interval ([0, 0] if inactive)
  std::optional<double> forced_accel_mps2;   ///< emergency brake or minimal-risk profile
  double curvature_limit_1pm = 0.0;          ///< allowed |curvature| command
  FaultSet faults;                           ///< active this tick
  std::vector<Event> events;                 ///< emitted this tick (plus gate()'s of last tick)
};

}  // namespace sp::sup
