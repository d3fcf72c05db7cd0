// Configuration of the closed-loop driving stack (one control tick per physics step).
//
// Contract: every field has a default with its unit; validate() returns "" when usable, else the
// first problem naming the field. DrivingStack's constructor throws std::invalid_argument on a
// non-empty answer, so a bad configuration fails before the loop starts.
#pragma once

#include <string>

#include "controllers/curvature_limiter.h"
#include "supervisor/limits.h"

namespace sp::app {

struct StackConfig {
  int camera_period_steps = 5;        ///< camera + policies every N physics steps (20 Hz at 100 Hz)
  double obstacle_range_m = 45.0;     ///< World::obstacle_ahead ray-cast range
  double preview_min_m = 6.0;         ///< curvature preview ahead of the car, at least this
  double preview_time_s = 3.0;        ///< ... and this many seconds at the current speed
  double preview_step_m = 1.0;        ///< sampling of the preview
  std::string tree_file = "assets/trees/demo.xml";
  std::string speed_controller_file = "assets/controllers/speed_controller.yaml";
  sup::SupervisorLimits supervisor;
  ctl::CurvatureLimits curvature;

  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::app
