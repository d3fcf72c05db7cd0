#include "runtime/sim/operator.h"

#include <algorithm>

namespace sp::rt {

Operator::Operator(const sim::Track& track, OperatorConfig config, std::optional<ScriptedOverride> script)
    : config_(config), script_(script), human_(track, sim::driver_style("normal")) {}

void Operator::key(char k, KeyEdge edge) {
  const bool down = edge != KeyEdge::kUp;
  switch (k) {
    case 'e': engage_ = down; break;
    case 'c': cancel_ = down; break;
    case 'b': brake_ = down; break;
    case 'g': gas_ = down; break;
    case 'a': left_ = down; break;
    case 'd': right_ = down; break;
    default: break;
  }
  if (edge == KeyEdge::kTap && (k == 'b' || k == 'g' || k == 'a' || k == 'd')) tapped_.push_back(k);
}

OperatorAction Operator::act(const sim::GroundTruth& truth, const CarDisplay& car, double dt_s) {
  OperatorAction a;
  const ActuatorCommand expert = human_.drive(truth, dt_s);
  const double t = truth.t_s;
  const bool disengaged = car.state == sup::State::kDisengaged;
  if (car.system_drives) was_engaged_ = true;

  // Buttons of the safety driver.
  if (config_.engage_at_s >= 0.0 && !engaged_once_ && t >= config_.engage_at_s) {
    engage_ = true;
    engaged_once_ = true;
  }
  if (disengaged) {
    disengaged_for_s_ += dt_s;
    if (config_.auto_engage_after_s > 0 && disengaged_for_s_ >= config_.auto_engage_after_s) {
      engage_ = true;
      disengaged_for_s_ = 0.0;
    }
  } else {
    disengaged_for_s_ = 0.0;
  }
  request_for_s_ = car.takeover_request ? request_for_s_ + dt_s : 0.0;
  if (config_.takeover_after_s >= 0.0 && car.takeover_request && request_for_s_ >= config_.takeover_after_s &&
      !driving_) {
    cancel_ = true;
    driving_ = true;
  }
  if (config_.takeover_when_rolling && was_engaged_ && !car.system_drives &&
      truth.ego.speed_mps >= config_.rolling_speed_mps)
    driving_ = true;

  const bool scripted = script_ && t >= script_->start_s;
  const bool in_window = scripted && t < script_->start_s + script_->duration_s;
  if (in_window && script_->kind == OverrideKind::kBrake) driving_ = true;
  // Engaging hands the car back: the operator's hands and feet come off.
  if (engage_ && !(in_window && script_->kind == OverrideKind::kBrake)) driving_ = false;
  if (engage_) {
    press(engage_until_s_, t);
    was_engaged_ = false;  // re-armed: "released while rolling" counts once the system drove
  }
  if (cancel_) press(cancel_until_s_, t);

  const double torque = (left_ ? config_.steer_torque_nm : 0.0) - (right_ ? config_.steer_torque_nm : 0.0);
  a.input.engage = t < engage_until_s_;
  a.input.cancel = t < cancel_until_s_;
  if (driving_) {
    a.manual = expert;
    if (in_window && script_->kind == OverrideKind::kBrake)
      a.manual.accel_mps2 = std::min(expert.accel_mps2, config_.scripted_brake_mps2);
    a.input.brake_pressed = brake_ || a.manual.accel_mps2 < -0.3;
    a.input.gas_pressed = gas_ || a.manual.accel_mps2 > 0.1;
    a.driving = true;
  } else {
    a.input.brake_pressed = brake_;
    a.input.gas_pressed = gas_;
    if (brake_) a.manual.accel_mps2 = config_.brake_accel_mps2;
    else if (gas_) a.manual.accel_mps2 = config_.gas_accel_mps2;
    else a.manual.accel_mps2 = config_.expert_longitudinal ? expert.accel_mps2 : config_.coast_accel_mps2;
    a.manual.curvature_1pm = expert.curvature_1pm;
    if (in_window && script_->kind == OverrideKind::kGas) {
      a.input.gas_pressed = true;
      a.manual.accel_mps2 = std::max(expert.accel_mps2, config_.scripted_gas_min_mps2);
    }
    if (in_window && script_->kind == OverrideKind::kSteer) a.input.steer_torque_nm = config_.steer_torque_nm;
  }
  a.input.steer_torque_nm += torque;
  a.manual.curvature_1pm += config_.torque_curvature_1pm_per_nm * torque;
  a.gas_pedal_pct = a.input.gas_pressed ? std::clamp(a.manual.accel_mps2 * 30.0, 1.0, 100.0) : 0.0;
  // Button taps are latched into their press windows above; tapped keys last one tick.
  engage_ = false;
  cancel_ = false;
  for (char k : tapped_) key(k, KeyEdge::kUp);
  tapped_.clear();
  return a;
}

OperatorConfig safety_driver_operator() {
  OperatorConfig op;
  op.expert_longitudinal = true;  // the safety driver drives when the system does not
  op.engage_at_s = 1.0;
  op.auto_engage_after_s = 3.0;
  op.takeover_after_s = 1.0;
  return op;
}

}  // namespace sp::rt
