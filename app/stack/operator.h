// The person in the driver's seat, as the stack sees them: buttons and pedals (the demo's keys
// or a script), and what they drive themselves on the axes the system does not control.
//
// Keys (demo window and scripts): e engage, c cancel (momentary buttons, pressed for one tick
// on a tap), b brake, g gas, a / d steer torque left / right (held until released), o toggle
// the barrier, t drop the warning triangle, q quit (scenario and app keys, see apply_key()).
//
// Manual driving: the operator's wheel follows the lane (a human keeps the lane; modelled by
// the expert's path follower) plus the a/d torque; their pedals give gas / brake / coast, or,
// with expert_longitudinal, the expert's own speed control (the safety driver of endurance
// runs). auto_engage_after_s > 0 presses engage after that long disengaged (endurance).
//
// Contract: act() is a pure function of the ground truth, the supervisor's last state, dt and
// the key state; momentary buttons are released by act() after one tick.
#pragma once

#include <vector>

#include "supervisor/supervisor_io.h"
#include "supervisor/takeover_state_machine.h"
#include "track_sim/expert_driver.h"

namespace sp::app {

struct OperatorConfig {
  double gas_accel_mps2 = 1.5;        ///< pedal accel while gas is held (manual driving)
  double brake_accel_mps2 = -4.0;     ///< pedal decel while brake is held
  double coast_accel_mps2 = -0.3;     ///< neither pedal
  double steer_torque_nm = 3.0;       ///< torque while a / d is held (> override threshold)
  double torque_curvature_1pm_per_nm = 0.01;  ///< manual steering added per N m
  bool expert_longitudinal = false;   ///< no pedal: drive like the expert (safety driver)
  double auto_engage_after_s = -1.0;  ///< press engage after this long disengaged; <= 0: never
};

enum class KeyEdge { kTap, kDown, kUp };

struct OperatorAction {
  sup::OperatorInput input;
  ActuatorCommand manual;
};

class Operator {
 public:
  Operator(const sim::Track& track, OperatorConfig config);

  /// 'e','c' buttons; 'b','g','a','d' held keys. Other keys are ignored here (see apply_key).
  void key(char k, KeyEdge edge);
  OperatorAction act(const sim::GroundTruth& truth, sup::State last_state, double dt_s);

  [[nodiscard]] const OperatorConfig& config() const { return config_; }

 private:
  OperatorConfig config_;
  sim::ExpertDriver human_;
  bool engage_ = false, cancel_ = false, brake_ = false, gas_ = false, left_ = false, right_ = false;
  double disengaged_for_s_ = 0.0;
  std::vector<char> tapped_;  ///< held keys tapped this tick, released after act()
};

}  // namespace sp::app
