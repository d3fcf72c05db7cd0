// The person in the driver's seat of the simulated car: buttons and pedals (the demo's keys, a
// script, or the scripted safety driver of endurance runs and the fault matrix), and what they
// drive themselves on the axes the system does not control.
//
// Keys (demo window and scripts): e engage, c cancel (momentary buttons, held button_press_s
// on a tap, so a 20 ms CAN cycle sees them), b brake, g gas, a / d steer torque left / right (held until released), o toggle
// the barrier, t drop the warning triangle, q quit (scenario and app keys, see apply_key()).
//
// Manual driving: the operator's wheel follows the lane (a human keeps the lane; modelled by
// the expert's path follower) plus the a/d torque; their pedals give gas / brake / coast, or,
// with expert_longitudinal, the expert's own speed control.
// The safety driver (all optional, off by default):
//   engage_at_s            presses engage once at that time;
//   auto_engage_after_s    presses engage after that long disengaged, if the car is not held
//                          by a fault (re-engage after a takeover: endurance);
//   takeover_after_s       answers a takeover request that lasted this long: presses cancel
//                          and drives like the expert until the next engage;
//   takeover_when_rolling  takes the car over for good when, after having been engaged, the
//                          system controls neither axis while the car still rolls (an operator
//                          does not let a car roll unsteered);
//   script                 one scripted override: brake (a firm brake, then drives: a takeover),
//                          gas (presses the pedal for duration_s), steer (holds torque and
//                          steers the lane for duration_s).
// While the operator drives (`driving`), the pedals they press are reported as such.
//
// Contract: act() is a pure function of the ground truth, what the car shows the driver (the
// supervisor's state, its takeover request, whether the system drives an axis), dt and the
// operator's own state; momentary buttons are released by act() after button_press_s.
#pragma once

#include <optional>
#include <vector>

#include "supervisor/supervisor_io.h"
#include "supervisor/takeover_state_machine.h"
#include "track_sim/expert_driver.h"

namespace sp::rt {

enum class KeyEdge { kTap, kDown, kUp };
enum class OverrideKind { kBrake, kGas, kSteer };

struct ScriptedOverride {
  OverrideKind kind = OverrideKind::kBrake;
  double start_s = 0.0;
  double duration_s = 1.0;
};

struct OperatorConfig {
  double gas_accel_mps2 = 1.5;        ///< pedal accel while gas is held (manual driving)
  double brake_accel_mps2 = -4.0;     ///< pedal decel while brake is held
  double coast_accel_mps2 = -0.3;     ///< neither pedal
  double steer_torque_nm = 3.0;       ///< torque while a / d is held (> override threshold)
  double torque_curvature_1pm_per_nm = 0.01;  ///< manual steering added per N m
  bool expert_longitudinal = false;   ///< no pedal: drive like the expert
  double engage_at_s = -1.0;          ///< press engage once at this time; < 0: never
  double auto_engage_after_s = -1.0;  ///< press engage after this long disengaged; <= 0: never
  double takeover_after_s = -1.0;     ///< answer a takeover request after this long; < 0: never
  bool takeover_when_rolling = false; ///< drive when the system releases a rolling car
  double rolling_speed_mps = 0.5;     ///< "rolling" above this
  double scripted_brake_mps2 = -3.0;  ///< the brake override's firm brake
  double scripted_gas_min_mps2 = 0.4; ///< the gas override presses at least this much
  double button_press_s = 0.1;        ///< how long a tapped button stays pressed
};

/// The safety driver of unattended simulated runs (endurance, record --policy net): engages at
/// 1 s, answers a takeover request after 1 s (cancel, then drives like the expert), drives like
/// the expert whenever the system does not, and re-engages after 3 s disengaged.
OperatorConfig safety_driver_operator();

/// What the car shows the driver, one tick late (a human reacts to what they saw).
struct CarDisplay {
  sup::State state = sup::State::kDisengaged;
  bool takeover_request = false;
  bool system_drives = false;  ///< the car executes an enabled request on some axis
};

struct OperatorAction {
  sup::OperatorInput input;  ///< pedals, buttons and torque as the car's sensors report them
  double gas_pedal_pct = 0.0;
  ActuatorCommand manual;    ///< what the operator's pedals and wheel ask of the car
  bool driving = false;      ///< the operator has taken the car over
};

class Operator {
 public:
  Operator(const sim::Track& track, OperatorConfig config,
           std::optional<ScriptedOverride> script = std::nullopt);

  /// 'e','c' buttons; 'b','g','a','d' held keys. Other keys are ignored here (see apply_key).
  void key(char k, KeyEdge edge);
  OperatorAction act(const sim::GroundTruth& truth, const CarDisplay& car, double dt_s);

  /// Schedules (or replaces) the scripted override, e.g. at a run-time chosen instant.
  void set_script(const ScriptedOverride& script) { script_ = script; }
  [[nodiscard]] const std::optional<ScriptedOverride>& script() const { return script_; }
  [[nodiscard]] const OperatorConfig& config() const { return config_; }
  [[nodiscard]] bool driving() const { return driving_; }

 private:
  OperatorConfig config_;
  std::optional<ScriptedOverride> script_;
  sim::ExpertDriver human_;
  void press(double& until_s, double t_s) { until_s = t_s + config_.button_press_s; }
  double engage_until_s_ = -1.0, cancel_until_s_ = -1.0;
  bool engage_ = false, cancel_ = false, brake_ = false, gas_ = false, left_ = false, right_ = false;
  bool engaged_once_ = false;  ///< engage_at_s done
  bool was_engaged_ = false;  ///< the system drove since the last engage press
  bool driving_ = false;
  double disengaged_for_s_ = 0.0;
  double request_for_s_ = 0.0;
  std::vector<char> tapped_;  ///< held keys tapped this tick, released after act()
};

}  // namespace sp::rt
