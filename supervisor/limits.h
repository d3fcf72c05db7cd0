// The supervisor's limits, one const struct per concern, commented field by field (the panda
// way: a table a reviewer can read against the standard it comes from). Defaults are the
// speedpilot track values; docs/supervisor.md lists each with its source (RSS, ISO 15622).
//
// Contract: every struct has validate(), returning "" when usable, else the first problem
// (naming the field). Supervisor's constructor throws on a non-empty answer, so a bad
// configuration fails at load time and never in the loop.
#pragma once

#include <cstdint>
#include <string>

#include "common/units.h"

namespace sp::sup {

/// Hard ceiling no configuration may reach: urban speeds only (< 60 kph anywhere, SPEC).
inline constexpr double kAbsoluteSpeedCeiling_mps = kph_to_mps(60.0);

struct SpeedLimits {
  double global_cap_mps = kph_to_mps(40.0);  ///< track cap (<= 40 kph on the track, < 60 anywhere)
  /// Lateral accel bound for the curvature cap (comfort). Below the curvature limiter's bound
  /// (3.0, LoopConfig checks the margin): at the cap speed the limiter still passes 20 % more
  /// than the curve's own curvature, so a car drifting out in a curve can be pulled back in.
  double a_lat_max_mps2 = 2.5;
  double min_curvature_1pm = 1e-4;      ///< |kappa| below this is a straight (no curvature cap)
  double max_curvature_1pm = 0.3;       ///< largest curvature command (steer limit, ~3.3 m radius)
  double a_lat_command_mps2 = 5.0;      ///< curvature command clamp |k| <= this / v^2 (> a_lat_max)
  double cap_tolerance_mps = 0.05;      ///< speed above cap + this counts as "over the cap"
  /// speed_cap_released is emitted only after the request has stayed 0.2 m/s under the cap for
  /// this long (a cap flickering at standstill, e.g. an obstacle distance dropping out for a
  /// tick, emitted applied / released every 50-100 ms); speed_cap_applied is immediate.
  double cap_release_hold_s = 0.5;
  /// Curvature preview: a curve d metres ahead caps the speed now at the largest v with
  ///   v * curve_preview_response_s + (v^2 - v_curve^2) / (2 * curve_preview_decel) <= d - margin,
  /// the speed from which the car still slows to the curve speed: first `response` seconds at
  /// v (actuator lag, and the jerk-limited swing from accelerating to braking), then this
  /// decel (well inside the -3.5 m/s^2 envelope, so a lagging controller keeps up).
  double curve_preview_decel_mps2 = 2.0;
  double curve_preview_response_s = 1.0;
  double curve_preview_margin_m = 2.0;

  [[nodiscard]] std::string validate() const;
};

/// Longitudinal envelope. Nominal values are ISO 15622 (ACC): -3.5 ... +2.0 m/s^2.
struct AccelLimits {
  double accel_max_mps2 = 2.0;          ///< largest accel command outside emergencies
  double accel_min_mps2 = -3.5;         ///< strongest comfort brake outside emergencies
  double emergency_decel_mps2 = -6.0;   ///< brake command inside the stop distance (< accel_min)

  [[nodiscard]] std::string validate() const;
};

/// RSS-style stop distance: d_req = v * t_react + v^2 / (2 * a_brake) + margin.
struct StopDistanceParams {
  double t_react_s = 0.5;     ///< supervisor tick + actuator lag (0.3 s) + allowance
  double a_brake_mps2 = 4.0;  ///< braking the distance assumes (> 0, <= |emergency decel|)
  double margin_m = 1.5;      ///< distance kept to the obstacle at standstill
  /// The speed cap plans a gentler stop than the emergency check: the largest v with
  /// v * cap_react_s + v^2 / (2 * cap_decel_mps2) + margin <= d. A car that follows the cap
  /// (decelerating at <= cap_decel, inside the -3.5 comfort envelope, with its lag) then stays
  /// outside required(v) instead of grazing it: riding a cap planned with a_brake = 4 m/s^2
  /// while the controller may only brake 3.5 ended in a few-centimetre emergency brake.
  double cap_decel_mps2 = 2.5;  ///< (0, a_brake]
  double cap_react_s = 1.5;     ///< >= t_react: 0.3 s actuator lag + ~1 s jerk-limited brake build-up
  /// Closing in: while the stop cap binds and the speed is within this of it, no positive
  /// acceleration. The cap falls as the car closes in; a car still accelerating when the cap
  /// crosses its speed needs ~1 s (lag, jerk limit) to brake and grazes required(v).
  double approach_band_mps = 1.0;
  /// The largest allowed acceleration is never above the stop cap's control barrier bound
  /// (stop_cap_accel_bound_mps2, for the nearest obstacle / conflict / corridor end): the slack
  /// h = d - cap_stop_distance(v) may shrink no faster than cap_recovery_rate * h, so a car
  /// above the cap is braked back onto it at this rate whatever the controller proposes.
  double cap_recovery_rate_1ps = 1.0;  ///< > 0
  double restart_clearance_m = 2.0;  ///< after an emergency stop, hold until the obstacle
                                     ///< is this much farther than where the car stopped

  [[nodiscard]] std::string validate() const;
};

/// Minimal-risk stop profiles: accel ramps toward decel at no more than the jerk bound.
struct MinimalRiskLimits {
  double soft_decel_mps2 = -2.0;       ///< after an ignored takeover request
  double soft_jerk_mps3 = 2.5;         ///< comfort jerk bound (SPEC p99 target)
  double critical_decel_mps2 = -3.5;   ///< after a critical fault (ISO 15622 envelope minimum)
  double critical_jerk_mps3 = 5.0;     ///< faster onset for critical faults
  double standstill_speed_mps = 0.1;   ///< below this the stop is complete -> disengaged

  [[nodiscard]] std::string validate() const;
};

/// Takeover timing, counted in supervisor ticks (openpilot counts its soft disable in steps).
struct TakeoverLimits {
  double tick_s = 0.01;                    ///< nominal supervisor period (100 Hz physics)
  std::int32_t takeover_request_ticks = 300;  ///< soft-disable countdown, 3 s at 100 Hz
  double steer_override_torque_nm = 1.5;   ///< |driver torque| above this overrides lateral
  double max_dt_s = 0.05;                  ///< dt above this (or <= 0, NaN) is a time fault
  /// Jerk at which positive acceleration is taken away on entering SoftDisabling (the interval's
  /// max ramps from the last gated accel to 0; validate() requires the countdown to be long
  /// enough for the ramp from accel_max, so a soft minimal-risk stop always starts at <= 0).
  double soft_disable_jerk_mps3 = 2.5;

  [[nodiscard]] std::string validate() const;
};

/// Camera-frame watchdog thresholds (camera nominal 20 Hz).
struct CameraWatchdogLimits {
  double stale_age_s = 0.25;           ///< t - frame stamp above this: stale (5 frames)
  std::int32_t frozen_repeats = 5;     ///< identical content hash on this many new frames: frozen
  double min_rate_hz = 15.0;           ///< filtered frame rate below this: rate drop
  double nominal_rate_hz = 20.0;       ///< initial estimate of the rate filter
  double rate_filter_alpha = 0.2;      ///< EMA weight of each new frame interval
  double future_tolerance_s = 0.005;   ///< a frame stamped later than t + this is invalid

  [[nodiscard]] std::string validate() const;
};

/// Network-output watchdog thresholds (speed and lateral nets).
struct NetworkWatchdogLimits {
  double late_s = 0.25;                ///< output older than this: late
  double max_target_speed_mps = kAbsoluteSpeedCeiling_mps;  ///< above: out of range
  double max_curvature_1pm = 0.5;      ///< |kappa| above: out of range (beyond any steer)
  double future_tolerance_s = 0.005;   ///< an output stamped later than t + this is late

  [[nodiscard]] std::string validate() const;
};

/// Vehicle-bus watchdog thresholds (CAN rx/tx health as the I/O layer reports it).
struct BusWatchdogLimits {
  double vehicle_msg_timeout_s = 0.05;   ///< speed/state message age limit (5 ticks)
  double heartbeat_timeout_s = 0.2;      ///< actuator heartbeat age limit
  double error_budget = 3.0;             ///< leaky bucket level above which errors are a fault
  double error_leak_per_s = 1.0;         ///< bucket drains this many errors per second
  double future_tolerance_s = 0.005;     ///< an age below -this (future-stamped message) is a timeout

  [[nodiscard]] std::string validate() const;
};

/// Two independent speed sources (wheel speed vs. e.g. GNSS/motor) must agree.
struct SpeedAgreementLimits {
  double abs_tolerance_mps = 1.0;      ///< allowed |v1 - v2| at low speed
  double rel_tolerance = 0.15;         ///< allowed fraction of the larger speed
  double persist_s = 0.2;              ///< disagreement must last this long to be a fault

  [[nodiscard]] std::string validate() const;
};

/// The car's footprint for the swept-path guard, in the vehicle frame (x forward, y left,
/// origin at the VehicleState reference point). Defaults: the simulator's car (4.3 x 1.8 m,
/// reference point at the body centre, track_sim/vehicle_params.h).
struct VehicleFootprint {
  double length_m = 4.3;
  double width_m = 1.8;
  double centre_ahead_of_ref_m = 0.0;  ///< footprint centre this far ahead of the reference point

  [[nodiscard]] std::string validate() const;
};

/// Swept-path and corridor guard (path_guard.h): input watchdog and prediction settings.
struct PathGuardLimits {
  VehicleFootprint footprint;
  double obstacle_clearance_m = 0.2;   ///< footprint within radius + this of an obstacle: touch
  double sample_step_m = 0.25;         ///< arc-length step of the prediction
  double max_horizon_m = 60.0;         ///< longest prediction (corridor: 64 points <= 1 m apart)
  /// The commanded curvature is assumed to persist this long (20 network outputs at 20 Hz):
  /// the prediction follows it for max(persistence_min_m, v * lateral_persistence_s), no
  /// farther. A lateral policy that follows the lane corrects its command within that time
  /// (entering a curve, converging onto the centre); one that does not, leaves the corridor
  /// inside it. A constant arc over the whole stopping distance (40 m at 40 kph) flags every
  /// curve entry of a correct policy.
  double lateral_persistence_s = 1.0;
  double persistence_min_m = 3.0;
  /// An obstacle conflict within this of the in-lane obstacle distance is that obstacle (the
  /// stop cap's job: no takeover request).
  double same_obstacle_tolerance_m = 1.0;
  /// A conflict this close or closer than required_stop_distance_m(v) + request_margin_m is a
  /// fault (takeover request); farther ones only cap the speed. The margin makes a car that the
  /// guard's cap brought to a stop (it stands ~stop.margin_m short) raise the request too.
  double request_margin_m = 1.0;
  /// Recovery (only where a lateral fallback exists to perform it, SupervisorInput::
  /// fallback_curvature_1pm): a conflict of the command is no fault and caps nothing while the
  /// fallback could still recover — holding the command for recovery_hold_s (the source switch,
  /// the command's way to the wheel: one control tick and one CAN frame, and a network frame,
  /// with margin), then steering as the fallback does (pure pursuit of the corridor's
  /// centreline, lookahead max(recovery_lookahead_min_m, v * recovery_lookahead_s)), no faster
  /// than recovery_rate_1pmps and within the curvature limiter's bound at the speed, keeps the
  /// footprint recovery_edge_margin_m inside the corridor and clear of the obstacles up to the
  /// horizon. A late but right lane follower (turning in at the curve, not before it) keeps the
  /// wheel; a wrong one loses it while the fallback can still recover, as the hold covers the
  /// reaction.
  double recovery_hold_s = 0.2;
  /// Must not exceed the curvature limiter's rate (controllers/curvature_limiter.h, checked by
  /// the runtime's LoopConfig): the recovery is modelled no faster than the car can steer.
  double recovery_rate_1pmps = 0.25;
  /// What the curvature limiter lets the wheel do (controllers/curvature_limiter.h: its
  /// geometric bound, lateral-acceleration bound and low-speed floor; LoopConfig checks they
  /// match): the recovery steers within min(max, a_lat / max(v, floor)^2), not within the
  /// supervisor's looser command clamp (speed.a_lat_command_mps2).
  double recovery_max_curvature_1pm = 0.25;
  double recovery_max_lateral_accel_mps2 = 3.0;
  double recovery_min_speed_mps = 2.0;
  /// The runtime's map follower's lookahead (runtime/map_inputs.h; LoopConfig checks they match).
  double recovery_lookahead_min_m = 6.0;
  double recovery_lookahead_s = 1.5;
  /// The recovery must keep the footprint this far inside the corridor's edge: on the lane,
  /// not in the corridor's margin beyond it (the runtime's map.corridor_margin_m, checked by
  /// LoopConfig).
  double recovery_edge_margin_m = 0.5;
  double stale_age_s = 0.25;           ///< t - stamp above this: stale (fault)
  double future_tolerance_s = 0.005;   ///< stamp later than t + this: invalid (fault)
  double max_point_spacing_m = 1.05;   ///< corridor centreline spacing above this: invalid
  double max_obstacle_radius_m = 5.0;  ///< a larger reported radius is invalid
  /// Required inputs: valid == false is a fault from the start. Otherwise an input that has
  /// never been valid is "unavailable" (not checked, no fault: e.g. a car without a map) and
  /// becomes required from its first valid message on.
  bool obstacles_required = false;
  bool corridor_required = false;

  [[nodiscard]] std::string validate() const;
};

/// Liveness: no state may hold the car still without end.
struct LivenessLimits {
  /// Standing engaged (Engaged / Overriding with the longitudinal axis active, speed at or below
  /// mrm.standstill_speed_mps) for longer than this is a fault (standstill_timeout, soft: a
  /// takeover request). Must exceed the longest legitimate wait in the simulator's scenarios:
  /// a barrier closes in 2 s (swing_time_s), stays closed <= 10 s (closed_s, default range
  /// 3-10 s) and opens in 2 s: 14 s; a triangle is removed <= 8 s after the car stopped
  /// (wait_s 3-8 s); a lead vehicle stops <= 5 s (stop_s 2-5 s).
  double standstill_timeout_s = 30.0;

  [[nodiscard]] std::string validate() const;
};

/// Everything the supervisor is configured with.
/// Lane tracking: a lateral policy that steers the car persistently off the lane centre (a
/// biased network drives a steady offset that the swept-path guard never sees leave the
/// corridor) is a fault. The offset of the reference point from the corridor's centreline is
/// low-pass filtered (first order, time_constant_s) while the system steers; |filtered| above
/// max_offset_m raises lane_tracking_error (soft: takeover request, the lateral fallback
/// steers). The filter passes the short excursions of a correct policy (a chicane's lane
/// shift, a curve entry: under a second) and holds a steady offset. The filter lags a fast
/// drift (a frozen output in a curve: 1.3 m off before the filtered value reaches 0.4 m), so the
/// raw offset is bounded too: the footprint's side (|offset| + footprint half width) closer than
/// edge_margin_m to the corridor's edge raises the same fault at once. With the runtime's
/// corridor (lane / 2 + 0.5 m) that is a 1.8 m car 0.1 m past a 4 m lane's edge.
/// A policy that is only a little biased is held by its own correction at a steady offset under
/// max_offset_m (0.2-0.35 m for a +0.03 1/m bias on LateralNet) for as long as it drives, so
/// the offset is also averaged over distance (first order in arc length, sustained_distance_m:
/// nothing accumulates standing still, and a curve's inside line alternates sides from curve to
/// curve); |that| above sustained_offset_m raises the same fault.
struct LaneTrackingLimits {
  double max_offset_m = 0.4;
  double time_constant_s = 1.0;
  double edge_margin_m = 0.6;
  double sustained_offset_m = 0.2;
  double sustained_distance_m = 50.0;

  [[nodiscard]] std::string validate() const;
};

struct SupervisorLimits {
  SpeedLimits speed;
  AccelLimits accel;
  StopDistanceParams stop;
  MinimalRiskLimits mrm;
  TakeoverLimits takeover;
  CameraWatchdogLimits camera;
  NetworkWatchdogLimits network;
  BusWatchdogLimits bus;
  SpeedAgreementLimits agreement;
  PathGuardLimits path;
  LivenessLimits liveness;
  LaneTrackingLimits tracking;

  /// First problem of any member, prefixed with its struct name; "" when all are usable.
  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::sup
