#include "app/faults/sim_operator.h"

#include <algorithm>

namespace sp::app {

OperatorOutput SimOperator::step(double t_s, double speed_mps, bool system_active,
                                 const ActuatorCommand& expert) {
  OperatorOutput out;
  out.input.engage_button =
      t_s >= config_.engage_at_s && t_s < config_.engage_at_s + config_.engage_press_s;
  if (system_active) was_engaged_ = true;

  const bool scripted = script_ && t_s >= script_->start_s;
  const bool in_window = scripted && t_s < script_->start_s + script_->duration_s;
  if (scripted && script_->kind == OverrideKind::kBrake) driving_ = true;
  if (was_engaged_ && !system_active && speed_mps >= config_.drive_speed_mps) driving_ = true;

  if (driving_) {
    out.manual = expert;
    if (in_window && script_->kind == OverrideKind::kBrake)
      out.manual.accel_mps2 = std::min(expert.accel_mps2, config_.brake_mps2);
    out.input.brake_pressed = out.manual.accel_mps2 < -0.3;
    out.input.gas_pressed = out.manual.accel_mps2 > 0.1;
    out.input.gas_pedal_pct = std::clamp(out.manual.accel_mps2 * 30.0, 0.0, 100.0);
    out.driving = true;
    return out;
  }
  if (in_window && script_->kind == OverrideKind::kGas) {
    out.manual.accel_mps2 = std::max(expert.accel_mps2, config_.gas_min_mps2);
    out.input.gas_pressed = true;
    out.input.gas_pedal_pct = std::clamp(out.manual.accel_mps2 * 30.0, 0.0, 100.0);
  }
  if (in_window && script_->kind == OverrideKind::kSteer) {
    out.manual.curvature_1pm = expert.curvature_1pm;
    out.input.steer_torque_nm = config_.steer_torque_nm;
  }
  return out;
}

}  // namespace sp::app
