// The simulated car's end of the CAN link: the drive-by-wire gateway of a real car.
//
// Sensors -> bus: vehicle speed (10 ms), wheel speeds (20 ms), the operator's pedals, buttons
// and torque (20 ms), the forward range sensor (50 ms, from World::obstacle_ahead; no target
// in range is reported as the DBC's 200 m maximum, valid) and the gateway heartbeat (100 ms).
// Bus -> actuators (arbitration, per axis): the app's request is executed while it is enabled,
// not timed out, and the app heartbeat is fresh; otherwise the operator's pedals / wheel act.
// The brake pedal is mechanical: pressed, it wins over any acceleration request.
//
// Contract: step() is called once per physics tick with the injected clock, before the
// session steps; the returned command is what SimSession::step() receives. Requests the app
// sends during tick k are executed on tick k + 1 (one tick of transport delay).
#pragma once

#include "vehicle_io/can/vehicle_can_nodes.h"
#include "app/faults/sim_operator.h"
#include "track_sim/sim_session.h"

namespace sp::app {

/// Sensor faults the car side can carry (fault injection).
struct CarSensorFaults {
  double wheel_speed_scale = 1.0;  ///< 1 = healthy; e.g. 0.5 = a wheel-speed sensor fault
};

struct CarActuation {
  ActuatorCommand command;
  bool accel_by_app = false;  ///< the longitudinal command came from the app's request
  bool steer_by_app = false;
};

class CarSide {
 public:
  static constexpr double kRangeMax_m = 200.0;  ///< DBC range of SP_RANGE_SENSOR.DISTANCE

  CarSide(const can::SpeedpilotCodec& codec, can::CanBus& bus, double start_s);

  CarActuation step(double t_s, const sim::SimSession& session, const OperatorOutput& op,
                    const CarSensorFaults& faults = {});

  [[nodiscard]] const can::CarCanNode& node() const { return node_; }
  [[nodiscard]] can::BusHealth health(double t_s) const { return node_.health(t_s); }

 private:
  can::CarCanNode node_;
  double next_range_s_;
  can::RangeReading range_;
  bool last_by_app_ = false;
};

}  // namespace sp::app
