#include "runtime/sim/can_sim_vehicle.h"

#include <algorithm>

#include "vehicle_io/can/dbc_load.h"

namespace sp::rt {
namespace {

constexpr double kRangePeriod_s = 0.05;  // SP_RANGE_SENSOR cycle time

bool fresh(const can::BusHealth& h, const char* message) {
  const can::MessageHealth* m = h.find(message);
  return m != nullptr && !m->timed_out;
}

sup::State shown_state(can::AppState s) {
  switch (s) {
    case can::AppState::kEngaged: return sup::State::kEngaged;
    case can::AppState::kSoftDisable: return sup::State::kSoftDisabling;
    case can::AppState::kMinimalRiskStop: return sup::State::kMinimalRiskStop;
    default: return sup::State::kDisengaged;
  }
}

}  // namespace

CarGateway::CarGateway(const can::SpeedpilotCodec& codec, can::CanBus& bus, SimCar& car)
    : node_(codec, bus, car.session().clock().now_s()), car_(car), next_range_s_(car.session().clock().now_s()) {}

void CarGateway::publish(double t_s, const CarSensorFaults& faults) {
  const sim::GroundTruth& truth = car_.truth();
  const OperatorAction& op = car_.op();
  if (t_s + 1e-9 >= next_range_s_) {  // the range sensor samples at its own cycle
    const double d = car_.obstacle_distance_m();
    range_ = {std::min(d, kRangeMax_m), true};
    next_range_s_ += kRangePeriod_s;
  }
  can::CarOutputs out;
  out.speed = {truth.ego.speed_mps, true};
  out.motion = {truth.ego.accel_mps2, truth.ego.yaw_rate_rps, truth.ego.curvature_1pm};
  const double w = truth.ego.speed_mps * faults.wheel_speed_scale;
  out.wheels = {w, w, w, w};
  out.driver.brake_pressed = op.input.brake_pressed;
  out.driver.gas_pressed = op.input.gas_pressed;
  out.driver.engage_button = op.input.engage;
  out.driver.cancel_button = op.input.cancel;
  out.driver.gas_pedal_pct = op.gas_pedal_pct;
  out.driver.steer_torque_nm = op.input.steer_torque_nm;
  out.range = range_;
  const Localization l = car_.localization();
  out.localization = {l.s_m, l.lateral_m, l.heading_error_rad, l.valid};
  out.state = op.input.brake_pressed || op.input.gas_pressed ? can::DbwState::kOverride
              : last_by_app_                                 ? can::DbwState::kActive
                                                             : can::DbwState::kReady;
  node_.send_due(t_s, out);
}

void CarGateway::execute(double t_s, const Actuation* logged) {
  node_.poll(t_s);
  const can::BusHealth h = node_.health(t_s);
  const bool app_alive = fresh(h, "SP_APP_HEARTBEAT");
  const auto& accel = node_.accel_request();
  const auto& steer = node_.steer_request();
  Actuation request;
  request.t_s = t_s;
  request.accel_enabled = app_alive && accel && accel->enable && fresh(h, "SP_ACCEL_REQUEST");
  request.steer_enabled = app_alive && steer && steer->enable && fresh(h, "SP_STEER_REQUEST");
  if (accel) request.command.accel_mps2 = accel->accel_mps2;
  if (steer) request.command.curvature_1pm = steer->curvature_1pm;
  const auto& hb = node_.app_heartbeat();
  request.state = app_alive && hb ? shown_state(hb->state) : sup::State::kDisengaged;
  request.takeover_request =
      request.state == sup::State::kSoftDisabling || request.state == sup::State::kMinimalRiskStop;
  if (logged != nullptr) {
    request.events = logged->events;
    request.inside_stop_distance = logged->inside_stop_distance;
    request.stop_distance_m = logged->stop_distance_m;
    request.stop_required_m = logged->stop_required_m;
  }
  last_by_app_ = request.accel_enabled || request.steer_enabled;
  car_.drive(request);
}

CanSimVehicle::CanSimVehicle(SimCar& car, const std::string& dbc_path)
    : car_(car),
      db_(std::make_unique<can::Database>(can::load_dbc_file(dbc_path, {.strict = true}))),
      codec_(std::make_unique<can::SpeedpilotCodec>(*db_)),
      bus_("vcan0"),
      car_end_(bus_.connect()),
      app_end_(bus_.connect()),
      app_rx_(std::make_unique<FaultyBus>(*app_end_, *db_)),
      camera_(car),
      gateway_(std::make_unique<CarGateway>(*codec_, *car_end_, car)),
      app_(std::make_unique<CanVehicle>(*codec_, *app_rx_, car.session().clock(), &camera_,
                                        car.config().sim.physics_dt_s)) {}

CanSimVehicle::~CanSimVehicle() { bus_.set_tap(nullptr); }

void CanSimVehicle::set_tap(std::function<void(double, const can::CanFrame&)> tap) {
  if (!tap) {
    bus_.set_tap(nullptr);
    return;
  }
  bus_.set_tap([this, tap = std::move(tap)](const can::CanFrame& f) { tap(car_.session().clock().now_s(), f); });
}

VehicleSample CanSimVehicle::sense() {
  car_.sense();
  gateway_->publish(car_.session().clock().now_s(), car_faults_);
  VehicleSample s = app_->sense();
  // The object list comes with the camera (a detector on the app computer runs on its frames;
  // in simulation the privileged one), not over the bus.
  s.obstacles = car_.obstacles();
  return s;
}

void CanSimVehicle::actuate(const Actuation& a) {
  app_->actuate(a);
  gateway_->execute(car_.session().clock().now_s(), &a);
}

}  // namespace sp::rt
