#include "app/stack/stack_config.h"

#include <cmath>

namespace sp::app {

std::string StackConfig::validate() const {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (camera_period_steps < 1) return "camera_period_steps must be >= 1";
  if (!positive(obstacle_range_m)) return "obstacle_range_m must be > 0";
  if (!positive(preview_min_m)) return "preview_min_m must be > 0";
  if (!(std::isfinite(preview_time_s) && preview_time_s >= 0.0)) return "preview_time_s must be >= 0";
  if (!positive(preview_step_m)) return "preview_step_m must be > 0";
  if (tree_file.empty()) return "tree_file is empty";
  if (speed_controller_file.empty()) return "speed_controller_file is empty";
  if (const std::string e = supervisor.validate(); !e.empty()) return "supervisor." + e;
  if (const std::string e = curvature.validate(); !e.empty()) return "curvature." + e;
  return "";
}

}  // namespace sp::app
