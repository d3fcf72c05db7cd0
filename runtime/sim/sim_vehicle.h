// The simulator as the loop's vehicle, in-process: SimCar's signals straight into the sample
// (speed from the physics on both speed sources, no bus: always fresh), its camera frames, its
// perfect localisation, and actuate() = the gateway + one physics step.
//
// Contract: the VehiclePort contract; time is the session's SimClock (sense() reports it,
// actuate() advances it by one physics step).
#pragma once

#include "runtime/sim/sim_car.h"

namespace sp::rt {

class SimVehicle final : public VehiclePort {
 public:
  explicit SimVehicle(SimCar& car) : car_(car) {}  ///< car outlives the port
  VehicleSample sense() override;
  void actuate(const Actuation& actuation) override;
  [[nodiscard]] SimCar& car() { return car_; }

 private:
  SimCar& car_;
};

}  // namespace sp::rt
