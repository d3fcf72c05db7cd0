#include "runtime/can/can_vehicle.h"

#include <cmath>
#include <limits>

namespace sp::rt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double age_of(const can::BusHealth& h, const char* message) {
  const can::MessageHealth* m = h.find(message);
  return m != nullptr ? m->age_s : std::numeric_limits<double>::infinity();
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

can::AppState app_state(sup::State s) {
  switch (s) {
    case sup::State::kDisengaged: return can::AppState::kDisengaged;
    case sup::State::kEngaged:
    case sup::State::kOverriding: return can::AppState::kEngaged;
    case sup::State::kSoftDisabling: return can::AppState::kSoftDisable;
    case sup::State::kMinimalRiskStop: return can::AppState::kMinimalRiskStop;
  }
  return can::AppState::kFault;
}

CanVehicle::CanVehicle(const can::SpeedpilotCodec& codec, can::CanBus& bus, const Clock& clock,
                       CameraSource* camera, double nominal_dt_s)
    : node_(codec, bus, clock.now_s()),
      clock_(clock),
      camera_(camera),
      nominal_dt_s_(nominal_dt_s) {}

VehicleSample CanVehicle::sense() {
  const double t = clock_.now_s();
  node_.poll(t);
  VehicleSample s;
  s.t_s = t;
  s.dt_s = last_t_s_ < 0.0 ? nominal_dt_s_ : t - last_t_s_;
  last_t_s_ = t;
  const auto& v = node_.vehicle_speed();
  s.vehicle.speed_mps = v && v->valid ? v->speed_mps : kNaN;
  if (const auto& m = node_.vehicle_motion()) {
    s.vehicle.accel_mps2 = m->accel_mps2;
    s.vehicle.yaw_rate_rps = m->yaw_rate_rps;
    s.vehicle.curvature_1pm = m->curvature_1pm;
  } else {
    s.vehicle.accel_mps2 = s.vehicle.yaw_rate_rps = s.vehicle.curvature_1pm = kNaN;
  }
  const auto& w = node_.wheel_speeds();
  s.second_speed_mps = w ? 0.25 * (w->fl_mps + w->fr_mps + w->rl_mps + w->rr_mps) : kNaN;
  if (const auto& d = node_.driver_input()) {
    s.op.engage = d->engage_button;
    s.op.cancel = d->cancel_button;
    s.op.brake_pressed = d->brake_pressed;
    s.op.gas_pressed = d->gas_pressed;
    s.op.steer_torque_nm = d->steer_torque_nm;
  }
  const auto& r = node_.range();
  s.obstacle_distance_m = r && r->valid ? r->distance_m : kNaN;
  if (const auto& l = node_.localization(); l && l->valid) {
    s.localization.valid = true;
    s.localization.stamp_s = t;
    s.localization.s_m = l->s_m;
    s.localization.lateral_m = l->lateral_m;
    s.localization.heading_error_rad = l->heading_error_rad;
  }
  s.bus = supervisor_bus_health(node_.health(t));
  if (camera_ != nullptr) s.frame = camera_->poll(t);
  return s;
}

void CanVehicle::actuate(const Actuation& a) {
  can::AppOutputs o;
  o.accel = {a.command.accel_mps2, a.accel_enabled};
  o.steer = {a.command.curvature_1pm, a.steer_enabled};
  o.state = app_state(a.state);
  node_.send_due(clock_.now_s(), o);
}

bool CanVehicle::finished() const {
  return stop_.load() || (camera_ != nullptr && camera_->exhausted());
}

void CanVehicle::shutdown() {
  can::AppOutputs o;  // zero requests, both disabled, heartbeat "disengaged"
  const double t0 = clock_.now_s();
  // Every message once, back to back: the cyclic sender sends what is due at each stamp, so a
  // 100 ms window covers the heartbeat's cycle.
  for (int i = 0; i <= 10; ++i) node_.send_due(t0 + 0.01 * i, o);
}

}  // namespace sp::rt
