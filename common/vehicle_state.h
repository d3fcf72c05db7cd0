// The ego vehicle's measured state, as every layer sees it (sim or CAN rx). SI units.
#pragma once

namespace sp {

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;  ///< heading, counter-clockwise from +x
};

struct VehicleState {
  Pose2 pose;
  double speed_mps = 0.0;        ///< longitudinal speed, >= 0 (no reverse)
  double accel_mps2 = 0.0;       ///< measured longitudinal acceleration
  double yaw_rate_rps = 0.0;
  double steer_angle_rad = 0.0;  ///< road-wheel angle
  double curvature_1pm = 0.0;    ///< path curvature implied by the steer angle
};

/// What actuation receives every physics tick.
struct ActuatorCommand {
  double accel_mps2 = 0.0;       ///< requested longitudinal acceleration (negative brakes)
  double curvature_1pm = 0.0;    ///< requested path curvature (positive turns left)
};

}  // namespace sp
