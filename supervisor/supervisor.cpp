#include "supervisor/supervisor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "supervisor/command_gate.h"

namespace sp::sup {

struct Supervisor::Checks {
  double t_s = 0.0;       ///< time used by the watchdogs (last good time if t_s is invalid)
  double speed_mps = 0.0; ///< conservative speed: the larger valid source, ceiling if none
  FaultSet faults;
  StopDistanceCheck stop;
  SpeedCaps caps;
  SweptPath path;
  double curvature_limit_1pm = 0.0;
  double curvature_1pm = 0.0;  ///< the decision's curvature (from lateral_source), clamped
  LateralSource lateral_source = LateralSource::kNetwork;
  const char* lateral_reason = "";  ///< why the source is the fallback
  double tracking_offset_m = 0.0;   ///< filtered offset from the lane centre (LaneTrackingLimits)
  double sustained_offset_m = 0.0;  ///< the offset averaged over distance (LaneTrackingLimits)
  bool over_cap = false;
  bool closing_in = false;  ///< the stop cap binds and the speed is within approach_band of it
  /// The stop cap's barrier bound (stop_cap_accel_bound_mps2) for the nearest of the obstacle,
  /// the guard's conflict and the corridor's end, >= accel_min: the decision never allows more.
  double barrier_max_mps2 = std::numeric_limits<double>::infinity();
  bool no_entry = false;  ///< some no-entry condition holds (see no_entry_reasons)
};

namespace {

/// The no-entry conditions, as a table: any row holding refuses an engage request.
struct NoEntryRow {
  bool holds;
  const char* reason;
};

template <typename ChecksT>
std::array<NoEntryRow, 6> no_entry_table(const ChecksT& c, const OperatorInput& op) {
  return {{
      {c.faults.any(), "faults"},
      {c.over_cap, "over_speed_cap"},
      {c.stop.inside, "inside_stop_distance"},
      {op.brake_pressed, "brake_pressed"},
      {op.gas_pressed, "gas_pressed"},
      {op.cancel, "cancel_pressed"},
  }};
}

/// Rendered only when an engage request is refused: "faults[camera_stale],brake_pressed".
template <typename ChecksT>
std::string no_entry_reasons(const ChecksT& c, const OperatorInput& op) {
  std::string out;
  for (const NoEntryRow& row : no_entry_table(c, op)) {
    if (!row.holds) continue;
    if (!out.empty()) out += ',';
    out += row.reason;
  }
  if (c.faults.any()) out += " [" + c.faults.names() + "]";
  return out;
}

/// The largest acceleration allowed under the caps: `free` when under them all; 0 over a cap
/// or closing in on a binding stop cap; never more than the stop cap's barrier bound.
template <typename ChecksT>
double capped_max(const ChecksT& c, double free) {
  return std::min(c.over_cap || c.closing_in ? 0.0 : free, c.barrier_max_mps2);
}

}  // namespace

Supervisor::Supervisor(const SupervisorLimits& limits)
      : limits_(limits),
      camera_(limits.camera),
      bus_(limits.bus),
      agreement_(limits.agreement),
      obstacles_required_(limits.path.obstacles_required),
      corridor_required_(limits.path.corridor_required) {
  if (const std::string problem = limits_.validate(); !problem.empty()) {
    throw std::invalid_argument("supervisor limits: " + problem);
  }
}

const char* lateral_source_name(LateralSource s) {
  switch (s) {
    case LateralSource::kNetwork: return "network";
    case LateralSource::kFallback: return "fallback";
  }
  return "unknown";
}

void Supervisor::emit(SupervisorDecision& d, EventKind kind, std::string detail) {
  d.events.push_back(Event{d.t_s, kind, std::move(detail)});
}

SupervisorDecision Supervisor::step(const SupervisorInput& in) {
  const bool time_ok = std::isfinite(in.t_s) && std::isfinite(in.dt_s) && in.dt_s > 0.0 &&
                       in.dt_s <= limits_.takeover.max_dt_s && (!have_time_ || in.t_s > last_t_s_);
  if (time_ok) {
    last_t_s_ = in.t_s;
    have_time_ = true;
  }
  // Counters and timers never integrate a bad dt; the minimal-risk ramp keeps moving at the
  // nominal tick so that a time fault cannot freeze the stop.
  const double dt_s = time_ok ? in.dt_s : 0.0;
  const double ramp_dt_s = time_ok ? in.dt_s : limits_.takeover.tick_s;

  SupervisorDecision d;
  d.t_s = last_t_s_;
  d.events = std::exchange(pending_events_, {});

  const Checks c = run_checks(in, dt_s, time_ok);
  const FaultSet raised = c.faults.minus(last_faults_);
  if (raised.any()) {
    emit(d, EventKind::kFaultRaised, raised.names());
  }
  if (const FaultSet cleared = last_faults_.minus(c.faults); cleared.any()) {
    emit(d, EventKind::kFaultCleared, cleared.names());
  }
  if (raised.test(Fault::kSweptPathConflict)) {
    ++counters_.path_conflicts;
    emit(d, EventKind::kPathConflict,
         std::string(path_conflict_name(c.path.conflict)) +
             " s_m=" + std::to_string(c.path.conflict_s_m) +
             " curvature_1pm=" + std::to_string(c.path.curvature_1pm));
  }
  if (raised.test(Fault::kStandstillTimeout)) {
    ++counters_.standstill_timeouts;
    emit(d, EventKind::kStandstillTimeout, "standing_s=" + std::to_string(standing_s_));
  }
  last_faults_ = c.faults;

  if (c.lateral_source != last_lateral_source_) {
    emit(d, EventKind::kLateralSourceChanged,
         std::string(lateral_source_name(last_lateral_source_)) + "->" + lateral_source_name(c.lateral_source) +
             (c.lateral_source == LateralSource::kFallback ? std::string(" (") + c.lateral_reason + ")" : ""));
    last_lateral_source_ = c.lateral_source;
  }

  update_state(in, c, d);
  if (state_ == State::kDisengaged) steering_distrusted_ = false;  // the operator has the wheel
  fill_commands(in, c, ramp_dt_s, d);
  last_engage_button_ = in.op.engage;
  return d;
}

Supervisor::Checks Supervisor::run_checks(const SupervisorInput& in, double dt_s, bool time_ok) {
  Checks c;
  c.t_s = last_t_s_;
  FaultSet& f = c.faults;
  f.set(Fault::kTimeInvalid, !time_ok);

  const double v1 = in.vehicle.speed_mps;
  const double v2 = in.second_speed_mps;
  const bool v1_ok = std::isfinite(v1) && v1 >= 0.0;
  const bool v2_ok = std::isfinite(v2) && v2 >= 0.0;
  f.set(Fault::kVehicleStateInvalid, !v1_ok);
  c.speed_mps = v1_ok && v2_ok ? std::max(v1, v2)
                : v1_ok        ? v1
                : v2_ok        ? v2
                               : kAbsoluteSpeedCeiling_mps;

  const bool scenario_ok = !std::isnan(in.zone_speed_cap_mps) && in.zone_speed_cap_mps >= 0.0 &&
                           std::isfinite(in.path_curvature_1pm) &&
                           !std::isnan(in.path_curvature_distance_m) && in.path_curvature_distance_m >= 0.0 &&
                           !std::isnan(in.obstacle_distance_m) && in.obstacle_distance_m >= 0.0;
  f.set(Fault::kScenarioInputInvalid, !scenario_ok);

  f |= camera_.update(c.t_s, in.frame);
  f |= check_network_outputs(c.t_s, in.nets, limits_.network);
  f |= bus_.update(dt_s, in.bus);
  f.set(Fault::kSpeedDisagreement, agreement_.update(dt_s, v1, v2));
  f.set(Fault::kControllerNonFinite, controller_nonfinite_);

  // The networks' outputs are held at their last valid value (soft faults meanwhile): a NaN,
  // out-of-range or late output is not used.
  if (!f.test(Fault::kSpeedNetNonFinite) && !f.test(Fault::kSpeedNetOutOfRange) &&
      !f.test(Fault::kSpeedNetLate)) {
    last_valid_target_mps_ = in.nets.target_speed_mps;
  }
  if (!f.test(Fault::kLateralNetNonFinite) && !f.test(Fault::kLateralNetOutOfRange) &&
      !f.test(Fault::kLateralNetLate)) {
    last_valid_curvature_1pm_ = in.nets.curvature_1pm;
  }
  const double v = c.speed_mps;
  c.curvature_limit_1pm = v > 0.0 ? std::min(limits_.speed.max_curvature_1pm,
                                             limits_.speed.a_lat_command_mps2 / (v * v))
                                  : limits_.speed.max_curvature_1pm;
  c.curvature_1pm =
      std::clamp(last_valid_curvature_1pm_, -c.curvature_limit_1pm, c.curvature_limit_1pm);

  // Swept-path guard: along the commanded curvature (the driver's, measured, while the wheel
  // is overridden) for as long as a command persists (PathGuardLimits::lateral_persistence_s),
  // at most over the distance the cap plans to stop from the speed the car drives or is asked
  // to drive.
  const PathInputCheck pin = check_path_inputs(c.t_s, in.obstacles, obstacles_required_,
                                               in.corridor, corridor_required_, limits_.path);
  obstacles_required_ = obstacles_required_ || pin.obstacles_usable;
  corridor_required_ = corridor_required_ || pin.corridor_usable;
  f |= pin.faults;
  const bool torque = !(std::abs(in.op.steer_torque_nm) <= limits_.takeover.steer_override_torque_nm);
  const double measured_k = in.vehicle.curvature_1pm;
  const bool perception_fault =
      f.test(Fault::kCameraStale) || f.test(Fault::kCameraFrozen) || f.test(Fault::kCameraRateLow) ||
      f.test(Fault::kCameraStampInvalid) || f.test(Fault::kLateralNetNonFinite) ||
      f.test(Fault::kLateralNetOutOfRange) || f.test(Fault::kLateralNetLate);
  // The lateral source (see LateralSource): the fallback while perception is at fault or
  // once the network has steered into a conflict; the guard predicts along what will steer.
  const bool have_fallback = std::isfinite(in.fallback_curvature_1pm);
  const double fallback_k =
      have_fallback ? std::clamp(in.fallback_curvature_1pm, -c.curvature_limit_1pm, c.curvature_limit_1pm) : 0.0;
  if (have_fallback && (perception_fault || steering_distrusted_)) {
    c.lateral_source = LateralSource::kFallback;
    c.lateral_reason = steering_distrusted_ ? "network_distrusted" : "perception_fault";
    c.curvature_1pm = fallback_k;
  }
  const double predict_k = torque ? (std::isfinite(measured_k) ? measured_k : 0.0) : c.curvature_1pm;
  const double scan_v = std::max(v, std::min(last_valid_target_mps_, limits_.speed.global_cap_mps));
  const double persistence_m =
      std::max(limits_.path.persistence_min_m, scan_v * limits_.path.lateral_persistence_s);
  // A fallback can recover from a command that conflicts later than the recovery allows
  // (PathGuardLimits::recovery_*): such a conflict neither caps nor raises anything. The
  // operator's wheel is not recovered from.
  const RecoveryModel recovery = recovery_model(limits_.path, v, c.curvature_limit_1pm);
  c.path = predict_swept_path(predict_k, std::min(cap_stop_distance_m(scan_v, limits_.stop), persistence_m),
                              pin.obstacles_usable ? &in.obstacles : nullptr,
                              pin.corridor_usable ? &in.corridor : nullptr, limits_.path,
                              have_fallback && !torque ? &recovery : nullptr);
  const double conflict_m = c.path.recoverable ? std::numeric_limits<double>::infinity() : c.path.conflict_s_m;
  // The stop check brakes for the nearer of the obstacle in the lane and the guard's conflict.
  const double obstacle_m = std::isnan(in.obstacle_distance_m) || in.obstacle_distance_m < 0.0
                                ? 0.0
                                : in.obstacle_distance_m;
  // A takeover request is for what the steering causes: leaving the corridor, or touching an
  // obstacle before the one in the lane ahead. Stopping for the obstacle in the lane (a closed
  // barrier, a triangle, a stopped lead car) is the stop cap's normal job, not a fault.
  const bool steering_conflict =
      !c.path.recoverable &&
      (c.path.conflict == PathConflictKind::kCorridorExit ||
       (c.path.conflict == PathConflictKind::kObstacle &&
        c.path.conflict_s_m + limits_.path.same_obstacle_tolerance_m < obstacle_m));
  f.set(Fault::kSweptPathConflict,
        steering_conflict &&
            c.path.conflict_s_m <= required_stop_distance_m(v, limits_.stop) + limits_.path.request_margin_m);

  // Lane tracking (LaneTrackingLimits): the offset from the lane centre filtered over time and
  // averaged over distance while the system steers; both restart from 0 whenever the system
  // does not steer or has no corridor.
  const LaneTrackingLimits& lt = limits_.tracking;
  const bool system_steers = is_active(state_) && !torque;
  const double offset_m = pin.corridor_usable ? corridor_offset_m(in.corridor) : std::nan("");
  if (system_steers && std::isfinite(offset_m)) {
    const double alpha = dt_s / (lt.time_constant_s + dt_s);
    tracking_offset_m_ += alpha * (offset_m - tracking_offset_m_);
    const double ds_m = v * dt_s;
    sustained_offset_m_ += ds_m / (lt.sustained_distance_m + ds_m) * (offset_m - sustained_offset_m_);
  } else {
    tracking_offset_m_ = sustained_offset_m_ = 0.0;
  }
  c.tracking_offset_m = tracking_offset_m_;
  c.sustained_offset_m = sustained_offset_m_;
  const bool at_edge = system_steers && std::isfinite(offset_m) &&
                       std::abs(offset_m) + 0.5 * limits_.path.footprint.width_m >
                           in.corridor.half_width_m - lt.edge_margin_m;
  f.set(Fault::kLaneTrackingError, std::abs(tracking_offset_m_) > lt.max_offset_m ||
                                       std::abs(sustained_offset_m_) > lt.sustained_offset_m || at_edge);

  // The network's own command steers into a conflict or off the lane centre while the system
  // steers: the fallback steers from this tick on (the network keeps the wheel only when there
  // is no fallback: the caps then stop the car). Disengaged, nothing is latched (the guard's
  // fault is a no-entry condition then).
  const bool conflict = f.test(Fault::kSweptPathConflict);
  if ((conflict || f.test(Fault::kLaneTrackingError)) && system_steers &&
      c.lateral_source == LateralSource::kNetwork && have_fallback) {
    steering_distrusted_ = true;
    c.lateral_source = LateralSource::kFallback;
    c.lateral_reason = conflict ? "steering_conflict" : "lane_tracking_error";
    c.curvature_1pm = fallback_k;
  }
  c.stop = check_stop_distance(v, std::min(obstacle_m, conflict_m), limits_.stop);
  c.caps = combine_speed_caps(limits_.speed, in.zone_speed_cap_mps, in.path_curvature_1pm,
                              in.path_curvature_distance_m,
                              stop_cap_speed_mps(obstacle_m, limits_.stop),
                              stop_cap_speed_mps(std::min(conflict_m, c.path.corridor_end_m),
                                                 limits_.stop));
  c.over_cap = over_cap(v, c.caps.effective_mps, limits_.speed);
  c.closing_in = (c.caps.binding == CapSource::kStopDistance ||
                  c.caps.binding == CapSource::kSweptPath) &&
                 v >= c.caps.effective_mps - limits_.stop.approach_band_mps;
  // The barrier bound brakes along the stop cap: a car above the cap is brought back onto it
  // whatever the controller proposes (only taking positive acceleration away left the car to
  // rolling resistance, which falls behind the cap near the obstacle: the replica's lap-40
  // emergency brake at 0.17 m/s). Applied at every distance, it falls continuously as the car
  // nears the cap instead of stepping at the approach band's edge.
  c.barrier_max_mps2 = std::max(
      limits_.accel.accel_min_mps2,
      stop_cap_accel_bound_mps2(v, std::min({obstacle_m, conflict_m, c.path.corridor_end_m}), limits_.stop));

  // Liveness: standing engaged (longitudinal axis active) for longer than the bound.
  const bool standing = (state_ == State::kEngaged ||
                         (state_ == State::kOverriding && !in.op.gas_pressed)) &&
                        v <= limits_.mrm.standstill_speed_mps;
  standing_s_ = standing ? standing_s_ + dt_s : 0.0;
  f.set(Fault::kStandstillTimeout, standing_s_ > limits_.liveness.standstill_timeout_s);

  const auto rows = no_entry_table(c, in.op);
  c.no_entry = std::any_of(rows.begin(), rows.end(), [](const NoEntryRow& r) { return r.holds; });
  return c;
}

void Supervisor::update_state(const SupervisorInput& in, const Checks& c, SupervisorDecision& d) {
  const OperatorInput& op = in.op;
  const bool engage_edge = op.engage && !last_engage_button_;
  const bool torque = !(std::abs(op.steer_torque_nm) <= limits_.takeover.steer_override_torque_nm);

  if (engage_edge && state_ == State::kDisengaged && c.no_entry) {
    ++counters_.engage_refused;
    emit(d, EventKind::kEngageRefused, no_entry_reasons(c, op));
  }

  TriggerInputs ti;
  ti.brake = op.brake_pressed;
  ti.cancel = op.cancel;
  ti.standstill = c.speed_mps <= limits_.mrm.standstill_speed_mps;
  ti.timer_expired = takeover_ticks_ >= limits_.takeover.takeover_request_ticks;
  ti.critical_fault = c.faults.any_critical();
  ti.soft_fault = c.faults.any_soft();
  ti.gas = op.gas_pressed;
  ti.steer_torque = torque;
  ti.engage = engage_edge && !c.no_entry;

  const Trigger trigger = select_trigger(state_, ti);
  const State next = transition(state_, trigger);

  if (next != state_) {
    emit(d, EventKind::kStateChanged,
         std::string(state_name(state_)) + "->" + std::string(state_name(next)) + " (" +
             std::string(trigger_name(trigger)) + ")");
    const bool operator_trigger =
        trigger == Trigger::kBrake || trigger == Trigger::kCancel || trigger == Trigger::kGas;
    if (is_active(state_) && next == State::kDisengaged && operator_trigger) {
      ++counters_.operator_takeovers;
      emit(d, EventKind::kOperatorTakeover, std::string(trigger_name(trigger)));
    }
    if (next == State::kSoftDisabling) {
      takeover_ticks_ = 0;
      ++counters_.soft_disables;
      emit(d, EventKind::kTakeoverRequest, c.faults.names());
    }
    if (next == State::kMinimalRiskStop) {
      mrm_kind_ = c.faults.any_critical() ? MrmKind::kCritical : MrmKind::kSoft;
      mrm_accel_mps2_ = std::min(last_accel_mps2_, 0.0);
      ++counters_.minimal_risk_stops;
      emit(d, EventKind::kMinimalRiskStop, mrm_kind_ == MrmKind::kCritical ? "critical" : "soft");
    }
  } else if (state_ == State::kMinimalRiskStop && mrm_kind_ == MrmKind::kSoft &&
             c.faults.any_critical()) {
    mrm_kind_ = MrmKind::kCritical;
    emit(d, EventKind::kMinimalRiskStop, "critical (upgraded from soft)");
  }
  if (next == State::kSoftDisabling) ++takeover_ticks_;
  state_ = next;
}

void Supervisor::fill_commands(const SupervisorInput& in, const Checks& c, double ramp_dt_s,
                               SupervisorDecision& d) {
  const OperatorInput& op = in.op;
  const bool torque = !(std::abs(op.steer_torque_nm) <= limits_.takeover.steer_override_torque_nm);

  d.state = state_;
  d.faults = c.faults;
  d.caps = c.caps;
  d.stop = c.stop;
  d.active = is_active(state_);
  d.engaged = state_ == State::kEngaged || state_ == State::kOverriding;
  d.longitudinal_active = d.active && !(state_ == State::kOverriding && op.gas_pressed);
  d.lateral_active = d.active && !torque;
  d.takeover_request = state_ == State::kSoftDisabling || state_ == State::kMinimalRiskStop;

  d.path = c.path;
  d.standing_engaged_s = standing_s_;
  d.mrm_kind = mrm_kind_;
  d.target_speed_mps = std::min(last_valid_target_mps_, c.caps.effective_mps);
  d.curvature_limit_1pm = c.curvature_limit_1pm;
  d.target_curvature_1pm = c.curvature_1pm;
  d.lateral_source = c.lateral_source;
  d.tracking_offset_m = c.tracking_offset_m;
  d.sustained_offset_m = c.sustained_offset_m;

  const AccelLimits& a = limits_.accel;
  switch (state_) {
    case State::kDisengaged:
      d.accel = {0.0, 0.0};
      break;
    case State::kEngaged:
    case State::kOverriding:
      d.accel = {a.accel_min_mps2, capped_max(c, a.accel_max_mps2)};
      break;
    case State::kSoftDisabling: {
      // No positive accel while asking for a takeover: taken away at the soft-disable jerk
      // (a clamp straight to 0 stepped the command), at once when over / closing in on a cap.
      const double ramp = std::clamp(last_accel_mps2_ - limits_.takeover.soft_disable_jerk_mps3 * ramp_dt_s,
                                     0.0, a.accel_max_mps2);
      d.accel = {a.accel_min_mps2, capped_max(c, ramp)};
      break;
    }
    case State::kMinimalRiskStop:
      mrm_accel_mps2_ =
          next_mrm_accel_mps2(mrm_accel_mps2_, mrm_profile(mrm_kind_, limits_.mrm), ramp_dt_s);
      d.forced_accel_mps2 = mrm_accel_mps2_;
      d.accel = {mrm_accel_mps2_, mrm_accel_mps2_};
      break;
  }

  // Emergency brake: starts when the obstacle is inside the stop distance, stays latched to
  // standstill (releasing early would hand a too-close car back to a comfort-limited
  // controller), then holds the car until the obstacle is restart_clearance_m farther away.
  const StopDistanceParams& sp = limits_.stop;
  const bool standstill = c.speed_mps <= limits_.mrm.standstill_speed_mps;
  const bool was_emergency = emergency_;
  emergency_ = d.longitudinal_active && (c.stop.inside || (emergency_ && !standstill));
  if (was_emergency && !emergency_ && d.longitudinal_active) {
    standstill_hold_ = true;
    hold_distance_m_ = c.stop.distance_m;
  }
  if (standstill_hold_ && (!d.longitudinal_active || emergency_ ||
                           c.stop.distance_m >= hold_distance_m_ + sp.restart_clearance_m)) {
    standstill_hold_ = false;
    if (d.longitudinal_active && !emergency_) emit(d, EventKind::kStandstillHoldReleased, "");
  }
  if (emergency_) {
    d.forced_accel_mps2 = a.emergency_decel_mps2;
    d.accel = {a.emergency_decel_mps2, a.emergency_decel_mps2};
    mrm_accel_mps2_ = a.emergency_decel_mps2;  // a later profile ramps back from here
  } else if (standstill_hold_) {
    d.forced_accel_mps2 = a.accel_min_mps2;  // firm brake hold at standstill
    d.accel = {a.accel_min_mps2, a.accel_min_mps2};
  }
  if (!d.longitudinal_active) {
    d.forced_accel_mps2.reset();
    d.accel = {0.0, 0.0};
  }
  if (emergency_ != was_emergency) {
    if (emergency_) ++counters_.emergency_brakes;
    emit(d, emergency_ ? EventKind::kEmergencyBrakeStart : EventKind::kEmergencyBrakeEnd,
         "distance_m=" + std::to_string(c.stop.distance_m) +
             " required_m=" + std::to_string(c.stop.required_m));
  }

  // Applied as soon as the request exceeds the cap; released only once it has been 0.2 m/s
  // under it (or the axis inactive) for cap_release_hold_s, so neither a network hovering at a
  // cap nor a cap flickering at standstill flips the event (and the run log) every few ticks.
  constexpr double kCapEps_mps = 1e-6, kCapRelease_mps = 0.2;
  bool cap_applied = d.longitudinal_active && last_valid_target_mps_ > c.caps.effective_mps + kCapEps_mps;
  if (last_cap_applied_) {
    const bool clear = !d.longitudinal_active ||
                       last_valid_target_mps_ <= c.caps.effective_mps - kCapRelease_mps;
    cap_clear_s_ = clear ? cap_clear_s_ + ramp_dt_s : 0.0;
    cap_applied = !(clear && cap_clear_s_ >= limits_.speed.cap_release_hold_s);
  }
  if (!cap_applied) cap_clear_s_ = 0.0;
  if (cap_applied != last_cap_applied_) {
    if (cap_applied) ++counters_.speed_cap_applied;
    emit(d, cap_applied ? EventKind::kSpeedCapApplied : EventKind::kSpeedCapReleased,
         std::string(cap_source_name(c.caps.binding)));
    last_cap_applied_ = cap_applied;
  }
}

ActuatorCommand Supervisor::gate(const SupervisorDecision& decision,
                                 const ActuatorCommand& proposed) {
  const GateResult r = gate_command(decision, proposed, last_curvature_1pm_, limits_.accel);
  if (r.replaced) {
    ++counters_.commands_replaced;
    pending_events_.push_back(Event{decision.t_s, EventKind::kCommandReplaced,
                                    "accel=" + std::to_string(proposed.accel_mps2) +
                                        " curvature=" + std::to_string(proposed.curvature_1pm)});
  }
  controller_nonfinite_ = r.replaced;
  last_accel_mps2_ = r.command.accel_mps2;
  last_curvature_1pm_ = r.command.curvature_1pm;
  return r.command;
}

}  // namespace sp::sup
