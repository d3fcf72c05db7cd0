// The simulated car behind speedpilot's CAN link, in-process: the loop's vehicle is a
// CanVehicle (the same port `drive` uses on the real car) on one end of a virtual bus, and the
// simulated car's drive-by-wire gateway is on the other end. Only the camera bypasses the bus
// (a camera cable: SimCar's frames go to the CanVehicle's camera source), and with it the
// object list a camera detector would report (the simulator's privileged one).
//
//   sense():    the car senses (operator, camera), its gateway publishes speed, motion, wheel
//               speeds, driver input, range, localisation and its heartbeat when due; the
//               CanVehicle drains the bus into the sample
//   actuate(a): the CanVehicle sends its requests and heartbeat when due; the gateway drains
//               them and executes each axis whose request is enabled and fresh (and the app
//               heartbeat alive), the operator's command otherwise; the physics steps once
// Both ends run on the session's clock, so a request leaves and is executed in the same tick
// (what a 500 kbit/s bus does in a fraction of a millisecond); what differs from the direct
// port is the DBC quantisation and each message's cycle time.
//
// Fault injection: app_rx() corrupts what the app receives (FaultyBus), car_faults() the car's
// sensors. A tap sees every frame put on the bus with its time (candump logs).
//
// Contract: deterministic for the car's seed; construction throws on a bad DBC file.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "runtime/camera_source.h"
#include "runtime/can/can_vehicle.h"
#include "runtime/sim/faulty_bus.h"
#include "runtime/sim/sim_car.h"
#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/virtual_bus.h"

namespace sp::rt {

/// Sensor faults the car side can carry (fault injection).
struct CarSensorFaults {
  double wheel_speed_scale = 1.0;  ///< 1 = healthy; e.g. 0.5 = a wheel-speed sensor fault
};

/// The simulated car's drive-by-wire gateway on the CAN bus.
class CarGateway {
 public:
  static constexpr double kRangeMax_m = 200.0;  ///< DBC range of SP_RANGE_SENSOR.DISTANCE

  CarGateway(const can::SpeedpilotCodec& codec, can::CanBus& bus, SimCar& car);
  /// Sensors -> bus (what is due now). Call after car.sense().
  void publish(double t_s, const CarSensorFaults& faults = {});
  /// Bus -> actuators: drains the requests and drives the car one physics step. `logged`
  /// carries the app's decisions of this tick for the lap record (events, stop-distance edge:
  /// the in-process harness's data logger); a separate car-sim process passes none.
  void execute(double t_s, const Actuation* logged = nullptr);
  [[nodiscard]] const can::CarCanNode& node() const { return node_; }

 private:
  can::CarCanNode node_;
  SimCar& car_;
  double next_range_s_ = 0.0;
  can::RangeReading range_;
  bool last_by_app_ = false;
};

class CanSimVehicle final : public VehiclePort {
 public:
  CanSimVehicle(SimCar& car, const std::string& dbc_path);  ///< car outlives the port
  ~CanSimVehicle() override;

  VehicleSample sense() override;
  void actuate(const Actuation& actuation) override;

  [[nodiscard]] FaultyBus& app_rx() { return *app_rx_; }
  [[nodiscard]] CarSensorFaults& car_faults() { return car_faults_; }
  [[nodiscard]] const can::Database& database() const { return *db_; }
  [[nodiscard]] const can::VirtualBus& bus() const { return bus_; }
  [[nodiscard]] const CanVehicle& app() const { return *app_; }
  [[nodiscard]] const CarGateway& gateway() const { return *gateway_; }
  [[nodiscard]] SimCar& car() { return car_; }
  /// Sees every frame put on the bus, with the tick's time.
  void set_tap(std::function<void(double t_s, const can::CanFrame&)> tap);

 private:
  struct CarCamera final : CameraSource {
    explicit CarCamera(SimCar& c) : car(c) {}
    std::optional<CameraFrame> poll(double) override { return car.take_frame(); }
    SimCar& car;
  };

  SimCar& car_;
  std::unique_ptr<can::Database> db_;
  std::unique_ptr<can::SpeedpilotCodec> codec_;
  can::VirtualBus bus_;
  std::unique_ptr<can::VirtualBusEndpoint> car_end_;
  std::unique_ptr<can::VirtualBusEndpoint> app_end_;
  std::unique_ptr<FaultyBus> app_rx_;
  CarCamera camera_;
  CarSensorFaults car_faults_;
  std::unique_ptr<CarGateway> gateway_;
  std::unique_ptr<CanVehicle> app_;
};

}  // namespace sp::rt
