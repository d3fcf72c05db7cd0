#include "runtime/sim/sim_vehicle.h"

namespace sp::rt {

VehicleSample SimVehicle::sense() {
  car_.sense();
  const sim::GroundTruth& truth = car_.truth();
  VehicleSample s;
  s.t_s = truth.t_s;
  s.dt_s = car_.config().sim.physics_dt_s;
  s.vehicle = truth.ego;
  s.second_speed_mps = truth.ego.speed_mps;  // in-process: both sources read the physics
  s.op = car_.op().input;
  s.obstacle_distance_m = car_.obstacle_distance_m();
  s.bus = sup::BusHealth{};  // no bus: every signal is fresh
  s.localization = car_.localization();
  s.obstacles = car_.obstacles();
  s.frame = car_.take_frame();
  return s;
}

void SimVehicle::actuate(const Actuation& actuation) { car_.drive(actuation); }

}  // namespace sp::rt
