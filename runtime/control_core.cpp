#include "runtime/control_core.h"

#include <cmath>

namespace sp::rt {
namespace {

double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

ControlCore::ControlCore(const sup::SupervisorLimits& limits, ctl::SpeedController speed,
                         const ctl::CurvatureLimits& curvature)
    : supervisor_(limits), speed_(std::move(speed)), curvature_limits_(curvature) {}

const sup::SupervisorDecision& ControlCore::supervise(const TickInputs& in) {
  out_ = TickOutputs{};
  out_.decision = supervisor_.step(in.supervisor);
  return out_.decision;
}

void ControlCore::release_speed(const VehicleState& v) {
  const double a = finite_or_zero(v.accel_mps2);
  speed_.reset(a);
  out_.speed = ctl::SpeedOutput{};
  out_.speed.accel_mps2 = a;
  out_.proposed.accel_mps2 = a;
}

void ControlCore::release_lateral(const VehicleState& v) {
  const double k = finite_or_zero(v.curvature_1pm);
  curvature_state_.curvature_1pm = k;
  out_.curvature = ctl::CurvatureOutput{};
  out_.curvature.curvature_1pm = k;
  out_.proposed.curvature_1pm = k;
}

void ControlCore::control_speed(const TickInputs& in) {
  const sup::SupervisorDecision& d = out_.decision;
  const VehicleState& v = in.supervisor.vehicle;
  if (!d.longitudinal_active) {
    release_speed(v);
    return;
  }
  ctl::SpeedInput si;
  si.target_speed_mps = d.target_speed_mps;
  si.measured_speed_mps = v.speed_mps;
  si.emergency_min_accel_mps2 = d.forced_accel_mps2;
  si.cap_mps = d.caps.effective_mps;
  out_.speed = speed_.step(si, in.supervisor.dt_s);
  out_.proposed.accel_mps2 = out_.speed.accel_mps2;
}

void ControlCore::control_lateral(const TickInputs& in) {
  const sup::SupervisorDecision& d = out_.decision;
  const VehicleState& v = in.supervisor.vehicle;
  if (!d.lateral_active) {
    release_lateral(v);
    return;
  }
  // The supervisor chose the source (network or the map-path fallback, sup::LateralSource).
  out_.curvature = ctl::limit_curvature(curvature_limits_, curvature_state_, d.target_curvature_1pm,
                                        finite_or_zero(v.speed_mps), in.supervisor.dt_s);
  out_.proposed.curvature_1pm = out_.curvature.curvature_1pm;
}

void ControlCore::release(const TickInputs& in) {
  release_speed(in.supervisor.vehicle);
  release_lateral(in.supervisor.vehicle);
}

const TickOutputs& ControlCore::gate(const TickInputs&) {
  const sup::SupervisorDecision& d = out_.decision;
  out_.gated = supervisor_.gate(d, out_.proposed);
  out_.accel_enabled = d.longitudinal_active;
  out_.steer_enabled = d.lateral_active;
  if (d.longitudinal_active && d.forced_accel_mps2) speed_.reset(out_.gated.accel_mps2);
  return out_;
}

const TickOutputs& ControlCore::step(const TickInputs& in) {
  supervise(in);
  if (out_.decision.active) {
    control_speed(in);
    control_lateral(in);
  } else {
    release(in);
  }
  return gate(in);
}

}  // namespace sp::rt
