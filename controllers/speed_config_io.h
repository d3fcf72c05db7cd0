// Loads the speed controller's tuning from YAML (assets/controllers/speed_controller.yaml) and
// builds the controller with its fuzzy rule base.
//
// Contract: every key is optional (the struct defaults apply); an unknown key, a value of the
// wrong type, or a config that fails validate() throws LoadError naming the file, the line of
// the offending key and the reason. `fuzzy.rule_base` is resolved relative to the YAML file.
#pragma once

#include <string>

#include "controllers/speed_controller.h"
#include "controllers/speed_controller_config.h"

namespace sp::ctl {

struct SpeedControllerSetup {
  SpeedControllerConfig config;
  std::string rule_base_path;  ///< resolved path of the FLL file; empty when adapt_gains is off
};

SpeedControllerSetup load_speed_setup(const std::string& yaml_path);
/// `source_name` stands in for the file in messages; relative rule paths resolve against
/// `base_dir`.
SpeedControllerSetup parse_speed_setup(const std::string& yaml_text, const std::string& source_name,
                                       const std::string& base_dir);

/// Loads the YAML and, when adaptation is on, its rule base; ready to step.
SpeedController make_speed_controller(const std::string& yaml_path);
/// Same tuning with adaptation forced off: the fixed-gain baseline.
SpeedController make_fixed_gain_controller(const std::string& yaml_path);

}  // namespace sp::ctl
