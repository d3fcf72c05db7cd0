#include "app/stack/operator.h"

namespace sp::app {

Operator::Operator(const sim::Track& track, OperatorConfig config)
    : config_(config), human_(track, sim::driver_style("normal")) {}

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
  if (edge == KeyEdge::kTap && (k == 'b' || k == 'g' || k == 'a' || k == 'd')) {
    tapped_.push_back(k);
  }
}

OperatorAction Operator::act(const sim::GroundTruth& truth, sup::State last_state, double dt_s) {
  OperatorAction a;
  const ActuatorCommand expert = human_.drive(truth, dt_s);
  if (last_state == sup::State::kDisengaged) {
    disengaged_for_s_ += dt_s;
    if (config_.auto_engage_after_s > 0 && disengaged_for_s_ >= config_.auto_engage_after_s) {
      engage_ = true;
      disengaged_for_s_ = 0.0;
    }
  } else {
    disengaged_for_s_ = 0.0;
  }
  const double torque = (left_ ? config_.steer_torque_nm : 0.0) - (right_ ? config_.steer_torque_nm : 0.0);
  a.input.engage = engage_;
  a.input.cancel = cancel_;
  a.input.brake_pressed = brake_;
  a.input.gas_pressed = gas_;
  a.input.steer_torque_nm = torque;
  if (brake_) a.manual.accel_mps2 = config_.brake_accel_mps2;
  else if (gas_) a.manual.accel_mps2 = config_.gas_accel_mps2;
  else a.manual.accel_mps2 = config_.expert_longitudinal ? expert.accel_mps2 : config_.coast_accel_mps2;
  a.manual.curvature_1pm = expert.curvature_1pm + config_.torque_curvature_1pm_per_nm * torque;
  // Momentary buttons and tapped keys last one tick.
  engage_ = false;
  cancel_ = false;
  for (char k : tapped_) key(k, KeyEdge::kUp);
  tapped_.clear();
  return a;
}

}  // namespace sp::app
