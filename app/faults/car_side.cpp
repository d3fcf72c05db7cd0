#include "app/faults/car_side.h"

#include <algorithm>

namespace sp::app {
namespace {

constexpr double kRangePeriod_s = 0.05;  // SP_RANGE_SENSOR cycle time

bool fresh(const can::BusHealth& h, const char* message) {
  const can::MessageHealth* m = h.find(message);
  return m != nullptr && !m->timed_out;
}

}  // namespace

CarSide::CarSide(const can::SpeedpilotCodec& codec, can::CanBus& bus, double start_s)
    : node_(codec, bus, start_s), next_range_s_(start_s) {}

CarActuation CarSide::step(double t_s, const sim::SimSession& session, const OperatorOutput& op,
                           const CarSensorFaults& faults) {
  const VehicleState ego = session.world().ego();
  if (t_s + 1e-9 >= next_range_s_) {  // the range sensor samples at its own cycle
    const auto hit = session.world().obstacle_ahead(kRangeMax_m);
    range_ = {hit ? std::min(hit->distance_m, kRangeMax_m) : kRangeMax_m, true};
    next_range_s_ += kRangePeriod_s;
  }
  can::CarOutputs out;
  out.speed = {ego.speed_mps, true};
  const double w = ego.speed_mps * faults.wheel_speed_scale;
  out.wheels = {w, w, w, w};
  out.driver = op.input;
  out.range = range_;
  out.state = op.input.brake_pressed || op.input.gas_pressed ? can::DbwState::kOverride
              : last_by_app_                                 ? can::DbwState::kActive
                                                             : can::DbwState::kReady;
  node_.step(t_s, out);

  const can::BusHealth h = node_.health(t_s);
  const bool app_alive = fresh(h, "SP_APP_HEARTBEAT");
  const auto& accel = node_.accel_request();
  const auto& steer = node_.steer_request();
  CarActuation a;
  a.accel_by_app = app_alive && accel && accel->enable && fresh(h, "SP_ACCEL_REQUEST");
  a.steer_by_app = app_alive && steer && steer->enable && fresh(h, "SP_STEER_REQUEST");
  a.command.accel_mps2 = a.accel_by_app ? accel->accel_mps2 : op.manual.accel_mps2;
  a.command.curvature_1pm = a.steer_by_app ? steer->curvature_1pm : op.manual.curvature_1pm;
  if (op.input.brake_pressed) {
    a.command.accel_mps2 = std::min(a.command.accel_mps2, op.manual.accel_mps2);
    a.accel_by_app = false;
  }
  last_by_app_ = a.accel_by_app || a.steer_by_app;
  return a;
}

}  // namespace sp::app
