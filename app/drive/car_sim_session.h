// `speedpilot car-sim`: the simulated car as the other end of a CAN bus — what a drive-by-wire
// car is to `speedpilot drive`. The car (SimCar: physics, scenario, the safety driver in its
// seat, the forward camera) and its gateway (rt::CarGateway: sensors out, requests in) on one
// bus endpoint, on the session's clock.
//
// Per tick: sense() (the car's sensors, the operator, a camera frame when due, published on
// the bus), then — once the app has had its turn — execute() (the requests received are
// executed, the physics steps once). Frames go to the frame sink (a pipe to the `drive`
// process, or straight to the other runtime in a test).
//
// Contract: deterministic for (track, seed, the bus traffic); construction throws on a bad DBC.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "runtime/sim/can_sim_vehicle.h"
#include "runtime/sim/forward_camera.h"
#include "vehicle_io/can/dbc_database.h"

namespace sp::app {

struct CarSimOptions {
  std::uint64_t seed = 1;
  std::string dbc_file = "assets/can/speedpilot.dbc";
  rt::SimCarConfig car;  ///< car.sim.seed is replaced by seed
  std::string camera = "forward";  ///< forward or chase
};

class CarSimSession {
 public:
  using FrameSink = std::function<void(const rt::CameraFrame&)>;

  /// bus and track outlive the session.
  CarSimSession(const sim::Track& track, can::CanBus& bus, const CarSimOptions& options, FrameSink frames = nullptr);

  void sense();
  void execute();
  [[nodiscard]] rt::SimCar& car() { return *car_; }
  [[nodiscard]] const Clock& clock() const { return car_->session().clock(); }

 private:
  std::unique_ptr<can::Database> db_;
  std::unique_ptr<can::SpeedpilotCodec> codec_;
  std::unique_ptr<rt::SimCar> car_;
  std::unique_ptr<rt::CarGateway> gateway_;
  FrameSink frames_;
};

}  // namespace sp::app
