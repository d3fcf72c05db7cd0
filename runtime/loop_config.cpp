#include "runtime/loop_config.h"

#include <cmath>

namespace sp::rt {

std::string LoopConfig::validate() const {
  if (tree_file.empty()) return "tree_file is empty";
  if (speed_controller_file.empty()) return "speed_controller_file is empty";
  if (!(std::isfinite(first_policy_dt_s) && first_policy_dt_s > 0.0)) return "first_policy_dt_s must be > 0";
  if (const std::string e = map.validate(); !e.empty()) return "map." + e;
  if (const std::string e = supervisor.validate(); !e.empty()) return "supervisor." + e;
  if (const std::string e = curvature.validate(); !e.empty()) return "curvature." + e;
  return "";
}

}  // namespace sp::rt
