#include "app/stack/control_core.h"

namespace sp::app {

ControlCore::ControlCore(const sup::SupervisorLimits& limits, ctl::SpeedController speed,
                         const ctl::CurvatureLimits& curvature)
    : supervisor_(limits), speed_(std::move(speed)), curvature_limits_(curvature) {}

const sup::SupervisorDecision& ControlCore::supervise(const TickInputs& in) {
  out_ = TickOutputs{};
  out_.decision = supervisor_.step(in.supervisor);
  return out_.decision;
}

void ControlCore::control(const TickInputs& in) {
  control_speed(in);
  control_lateral(in);
}

void ControlCore::control_speed(const TickInputs& in) {
  const sup::SupervisorDecision& d = out_.decision;
  const VehicleState& v = in.supervisor.vehicle;
  if (d.longitudinal_active) {
    ctl::SpeedInput si;
    si.target_speed_mps = d.target_speed_mps;
    si.measured_speed_mps = v.speed_mps;
    si.emergency_min_accel_mps2 = d.forced_accel_mps2;
    out_.speed = speed_.step(si, in.supervisor.dt_s);
  } else {
    speed_.reset(v.accel_mps2);
    out_.speed = ctl::SpeedOutput{};
    out_.speed.accel_mps2 = v.accel_mps2;
  }
  out_.proposed.accel_mps2 = out_.speed.accel_mps2;
}

void ControlCore::control_lateral(const TickInputs& in) {
  const sup::SupervisorDecision& d = out_.decision;
  const VehicleState& v = in.supervisor.vehicle;
  if (d.lateral_active) {
    out_.curvature = ctl::limit_curvature(curvature_limits_, curvature_state_, d.target_curvature_1pm,
                                          v.speed_mps, in.supervisor.dt_s);
  } else {
    curvature_state_.curvature_1pm = v.curvature_1pm;
    out_.curvature = ctl::CurvatureOutput{};
    out_.curvature.curvature_1pm = v.curvature_1pm;
  }
  out_.proposed.curvature_1pm = out_.curvature.curvature_1pm;
}

const ActuatorCommand& ControlCore::gate(const TickInputs& in) {
  out_.gated = supervisor_.gate(out_.decision, out_.proposed);
  out_.actuated = out_.gated;
  if (!out_.decision.longitudinal_active) out_.actuated.accel_mps2 = in.manual.accel_mps2;
  if (!out_.decision.lateral_active) out_.actuated.curvature_1pm = in.manual.curvature_1pm;
  return out_.actuated;
}

const TickOutputs& ControlCore::step(const TickInputs& in) {
  supervise(in);
  control(in);
  gate(in);
  return out_;
}

}  // namespace sp::app
