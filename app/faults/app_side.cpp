#include "app/faults/app_side.h"

#include <cmath>
#include <limits>

namespace sp::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double age_of(const can::BusHealth& h, const char* message) {
  const can::MessageHealth* m = h.find(message);
  return m != nullptr ? m->age_s : std::numeric_limits<double>::infinity();
}

can::AppState app_state(sup::State s) {
  switch (s) {
    case sup::State::kDisengaged:
      return can::AppState::kDisengaged;
    case sup::State::kEngaged:
    case sup::State::kOverriding:
      return can::AppState::kEngaged;
    case sup::State::kSoftDisabling:
      return can::AppState::kSoftDisable;
    case sup::State::kMinimalRiskStop:
      return can::AppState::kMinimalRiskStop;
  }
  return can::AppState::kFault;
}

}  // namespace

sup::BusHealth supervisor_bus_health(const can::BusHealth& health) {
  sup::BusHealth out;
  out.vehicle_msg_age_s = age_of(health, "SP_VEHICLE_SPEED");
  out.heartbeat_age_s = age_of(health, "SP_CAR_HEARTBEAT");
  for (const can::MessageHealth& m : health.messages) {
    out.counter_errors_total += m.counter_errors;
    out.checksum_errors_total += m.checksum_errors;
  }
  return out;
}

AppSide::AppSide(const can::SpeedpilotCodec& codec, can::CanBus& bus, double start_s,
                 const sup::SupervisorLimits& limits, ctl::SpeedController speed,
                 const ctl::CurvatureLimits& curvature)
    : node_(codec, bus, start_s),
      supervisor_(limits),
      speed_(std::move(speed)),
      curvature_limits_(curvature) {}

sup::SupervisorInput AppSide::build_input(double t_s, double dt_s, const AppInputs& inputs) const {
  sup::SupervisorInput in;
  in.t_s = t_s;
  in.dt_s = dt_s;
  const auto& v = node_.vehicle_speed();
  in.vehicle.speed_mps = v && v->valid ? v->speed_mps : kNaN;
  const auto& w = node_.wheel_speeds();
  in.second_speed_mps = w ? 0.25 * (w->fl_mps + w->fr_mps + w->rl_mps + w->rr_mps) : kNaN;
  in.nets = inputs.perception.nets;
  in.frame = inputs.perception.frame;
  const auto& r = node_.range();
  in.obstacle_distance_m = r && r->valid ? r->distance_m : kNaN;
  in.zone_speed_cap_mps = inputs.zone_speed_cap_mps;
  in.path_curvature_1pm = inputs.path_curvature_1pm;
  in.path_curvature_distance_m = inputs.path_curvature_distance_m;
  if (const auto& d = node_.driver_input()) {
    in.op.engage = d->engage_button;
    in.op.cancel = d->cancel_button;
    in.op.brake_pressed = d->brake_pressed;
    in.op.gas_pressed = d->gas_pressed;
    in.op.steer_torque_nm = d->steer_torque_nm;
  }
  in.bus = supervisor_bus_health(node_.health(t_s));
  return in;
}

namespace {

bool perception_fault(const sup::FaultSet& f) {
  using sup::Fault;
  for (Fault x : {Fault::kCameraStale, Fault::kCameraFrozen, Fault::kCameraRateLow,
                  Fault::kCameraStampInvalid, Fault::kLateralNetNonFinite,
                  Fault::kLateralNetOutOfRange, Fault::kLateralNetLate})
    if (f.test(x)) return true;
  return false;
}

}  // namespace

ActuatorCommand AppSide::control(const sup::SupervisorDecision& d, double speed_mps, double dt_s,
                                 double map_follow_curvature_1pm) {
  ActuatorCommand proposed;
  const double v = std::isfinite(speed_mps) ? speed_mps : 0.0;
  if (d.longitudinal_active) {
    ctl::SpeedInput si{d.target_speed_mps, v, d.forced_accel_mps2};
    proposed.accel_mps2 = speed_.step(si, dt_s).accel_mps2;
    if (d.forced_accel_mps2) speed_.reset(*d.forced_accel_mps2);  // resume bumplessly
  } else {
    speed_.reset(0.0);
  }
  if (d.lateral_active) {
    const double request =
        perception_fault(d.faults) ? map_follow_curvature_1pm : d.target_curvature_1pm;
    proposed.curvature_1pm =
        ctl::limit_curvature(curvature_limits_, curvature_state_, request, v, dt_s).curvature_1pm;
  } else {
    proposed.curvature_1pm = curvature_state_.curvature_1pm;
  }
  return proposed;
}

const AppTick& AppSide::step(double t_s, double dt_s, const AppInputs& inputs,
                             const InputHook& hook) {
  // Receive first (outputs of the previous tick go out with this call's sends).
  node_.step(t_s, [&] {
    can::AppOutputs o;
    o.accel = {tick_.command.accel_mps2, tick_.decision.longitudinal_active};
    o.steer = {tick_.command.curvature_1pm, tick_.decision.lateral_active};
    o.state = app_state(tick_.decision.state);
    return o;
  }());
  tick_.input = build_input(t_s, dt_s, inputs);
  if (hook) hook(tick_.input);
  tick_.decision = supervisor_.step(tick_.input);
  tick_.proposed =
      control(tick_.decision, tick_.input.vehicle.speed_mps, dt_s, inputs.map_follow_curvature_1pm);
  tick_.command = supervisor_.gate(tick_.decision, tick_.proposed);
  return tick_;
}

}  // namespace sp::app
