// Configuration of the one control loop (one control tick per physics step).
//
// Contract: every field has a default with its unit; validate() returns "" when usable, else the
// first problem naming the field. ControlLoop's constructor throws std::invalid_argument on a
// non-empty answer, so a bad configuration fails before the loop starts.
#pragma once

#include <string>

#include "controllers/curvature_limiter.h"
#include "runtime/map_inputs.h"
#include "supervisor/limits.h"

namespace sp::rt {

/// The curvature limiter's lateral-acceleration bound over the curve cap's: at the cap speed
/// the limiter passes this many times the curve's own curvature (gen_9010 of the held-out suite
/// went off the road with the two bounds equal: docs/results.md, "Held-out suite").
inline constexpr double kCurveCapHeadroom = 1.15;

struct LoopConfig {
  std::string tree_file = "assets/trees/demo.xml";
  std::string speed_controller_file = "assets/controllers/speed_controller.yaml";
  double first_policy_dt_s = 0.05;  ///< PolicyContext::dt_s of the first frame (camera period)
  MapInputsConfig map;
  sup::SupervisorLimits supervisor;
  ctl::CurvatureLimits curvature;

  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::rt
