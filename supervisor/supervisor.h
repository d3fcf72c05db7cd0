// Supervisor facade: the one object the app calls every physics tick.
//
//   const SupervisorDecision d = supervisor.step(input);     // decide
//   controller gets d.target_speed_mps, d.target_curvature_1pm, d.accel
//   const ActuatorCommand out = supervisor.gate(d, proposed); // final command to actuation
//
// Contract: deterministic; time comes only from SupervisorInput (t_s, dt_s). step() never
// throws and never returns non-finite numbers; bad inputs become faults. gate() is deny by
// default (see command_gate.h). The constructor throws std::invalid_argument when the limits
// do not validate. Not thread-safe: one instance per control loop.
#pragma once

#include <vector>

#include "common/vehicle_state.h"
#include "supervisor/bus_watchdog.h"
#include "supervisor/camera_watchdog.h"
#include "supervisor/events.h"
#include "supervisor/limits.h"
#include "supervisor/minimal_risk_profile.h"
#include "supervisor/speed_agreement.h"
#include "supervisor/supervisor_io.h"

namespace sp::sup {

class Supervisor {
 public:
  explicit Supervisor(const SupervisorLimits& limits = {});

  SupervisorDecision step(const SupervisorInput& in);

  /// Final command for actuation (always finite, inside the decision's limits).
  ActuatorCommand gate(const SupervisorDecision& decision, const ActuatorCommand& proposed);

  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] const InterventionCounters& counters() const { return counters_; }
  [[nodiscard]] const SupervisorLimits& limits() const { return limits_; }

 private:
  struct Checks;  // everything measured this tick, before the state machine runs

  Checks run_checks(const SupervisorInput& in, double dt_s, bool time_ok);
  void emit(SupervisorDecision& d, EventKind kind, std::string detail);
  void update_state(const SupervisorInput& in, const Checks& c, SupervisorDecision& d);
  void fill_commands(const SupervisorInput& in, const Checks& c, double ramp_dt_s,
                     SupervisorDecision& d);

  SupervisorLimits limits_;
  CameraWatchdog camera_;
  BusWatchdog bus_;
  SpeedAgreement agreement_;

  State state_ = State::kDisengaged;
  MrmKind mrm_kind_ = MrmKind::kSoft;
  double mrm_accel_mps2_ = 0.0;
  std::int32_t takeover_ticks_ = 0;   ///< ticks shown of the current takeover request
  bool have_time_ = false;
  double last_t_s_ = 0.0;
  bool last_engage_button_ = false;
  FaultSet last_faults_;
  bool last_cap_applied_ = false;
  double cap_clear_s_ = 0.0;       ///< time the request has been under the cap while applied
  bool obstacles_required_ = false;  ///< latched on the first usable obstacle report
  bool corridor_required_ = false;   ///< latched on the first usable corridor
  double standing_s_ = 0.0;        ///< liveness: time standing engaged
  bool emergency_ = false;         ///< emergency brake latched until standstill
  bool standstill_hold_ = false;   ///< holding after an emergency stop
  double hold_distance_m_ = 0.0;   ///< obstacle distance when the hold began
  double last_valid_target_mps_ = 0.0;
  double last_valid_curvature_1pm_ = 0.0;
  double tracking_offset_m_ = 0.0;     ///< lane tracking filter (LaneTrackingLimits)
  double sustained_offset_m_ = 0.0;    ///< lane tracking filter over distance
  bool steering_distrusted_ = false;  ///< a steering conflict latched the fallback until disengaged
  LateralSource last_lateral_source_ = LateralSource::kNetwork;

  // Written by gate(), read by the next step().
  bool controller_nonfinite_ = false;
  double last_accel_mps2_ = 0.0;
  double last_curvature_1pm_ = 0.0;
  std::vector<Event> pending_events_;

  InterventionCounters counters_;
};

}  // namespace sp::sup
