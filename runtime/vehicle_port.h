// The runtime's edge: what a vehicle reports each control tick and what it is asked to do.
// The one control loop (control_loop.h) sees only these types; what produces them sits behind
// VehiclePort: the simulator in-process (runtime/sim/sim_vehicle.h), the simulated car behind
// a CAN link (runtime/sim/can_sim_vehicle.h) or a real car over SocketCAN with a V4L2 / video
// camera (runtime/can/can_vehicle.h).
//
// Contract:
//   sense()       called once per tick, first; returns the vehicle's signals at the port's
//                 current time, with a camera frame when a new one arrived since the last
//                 call. A signal the vehicle did not deliver is NaN (the supervisor faults on
//                 it), never a made-up 0. Never throws for bad data.
//   actuate(a)    called once per tick, last, with the supervisor-gated command and the axes
//                 the system controls; the vehicle executes the enabled axes and leaves the
//                 others to the operator (its own pedals and wheel). A port that owns time
//                 (the simulator) advances it here by one physics step.
//   finished()    true when the vehicle has nothing more to give (end of a recorded input, a
//                 stop request such as Ctrl-C); the loop's callers stop ticking.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "common/vehicle_state.h"
#include "supervisor/supervisor_io.h"

namespace sp::rt {

/// A camera image with its stamp and sequence number (1, 2, ...; 0 = none yet).
struct CameraFrame {
  cv::Mat image;  ///< BGR, 8-bit
  std::uint64_t sequence = 0;
  double stamp_s = 0.0;  ///< capture time on the port's clock
};

/// Where the car is on its map (GNSS/INS + map matching on a car, the simulator's pose in
/// simulation). s is the arc length along the map's lap, lateral left of the lane centre.
struct Localization {
  bool valid = false;
  double stamp_s = 0.0;
  double s_m = 0.0;
  double lateral_m = 0.0;
  double heading_error_rad = 0.0;  ///< car heading minus lane heading, CCW positive
};

/// One tick of vehicle signals, as the vehicle reports them.
struct VehicleSample {
  double t_s = 0.0;
  double dt_s = 0.01;
  VehicleState vehicle;                     ///< primary measurements (NaN where missing)
  double second_speed_mps = std::numeric_limits<double>::quiet_NaN();  ///< independent source
  sup::OperatorInput op;                    ///< pedals, buttons, wheel torque
  double obstacle_distance_m = sup::kNoObstacle_m;  ///< range sensor (NaN: no reading)
  sup::BusHealth bus;                       ///< in-process vehicles: always fresh
  Localization localization;
  sup::PerceivedObstacles obstacles;        ///< object list in the vehicle frame (valid: reported)
  std::optional<CameraFrame> frame;         ///< a new frame this tick
};

/// What the loop asks of the vehicle this tick.
struct Actuation {
  double t_s = 0.0;
  ActuatorCommand command;        ///< gated by the supervisor
  bool accel_enabled = false;     ///< the vehicle executes command.accel_mps2
  bool steer_enabled = false;     ///< the vehicle executes command.curvature_1pm
  sup::State state = sup::State::kDisengaged;
  bool takeover_request = false;  ///< audible / visual request to the operator
  std::span<const sup::Event> events;  ///< the supervisor's decisions this tick
  bool inside_stop_distance = false;   ///< moving inside the RSS stop distance ...
  double stop_distance_m = 0.0;        ///< ... with the obstacle this far
  double stop_required_m = 0.0;        ///< ... and this much required
};

class VehiclePort {
 public:
  virtual ~VehiclePort() = default;
  virtual VehicleSample sense() = 0;
  virtual void actuate(const Actuation& actuation) = 0;
  [[nodiscard]] virtual bool finished() const { return false; }
};

}  // namespace sp::rt
