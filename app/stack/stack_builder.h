// Builds a DrivingStack from the command-line vocabulary: policy kind ("oracle" or "net"), the
// camera, the operator, seeds. One place so demo, endurance, tests and the bench wire the
// stack identically.
//
// Contract: make_parts() throws std::invalid_argument for an unknown policy kind and
// std::runtime_error when the net policy is asked for but unavailable (built without nets, or
// the model files are missing), naming what is missing.
#pragma once

#include <memory>
#include <string>

#include "app/stack/driving_stack.h"

namespace sp::app {

struct StackOptions {
  std::string policy = "oracle";     ///< "oracle" (privileged expert) or "net" (shipped models)
  bool lateral_net = true;           ///< false: lateral from the oracle even with --policy net
  bool speed_net = true;             ///< false: target speed from the oracle even with --policy net
  std::string style = "normal";      ///< expert style behind the oracle
  std::uint64_t seed = 1;
  OperatorConfig op;
  std::string models_dir = "assets/models";
  std::string speed_model = "speednet";      ///< under models_dir, or a path with a '/' (nets::Predictor::load)
  std::string lateral_model = "lateralnet";
  bool explain = false;                      ///< compute VisualBackProp masks (HUD)
  /// "forward": the simulator's forward camera renderer (appearance randomized per lap);
  /// "chase": the cheap top-down chase view (tests of the stack that do not need pixels).
  std::string camera = "forward";
};

StackParts make_parts(const sim::Track& track, const StackOptions& options);
/// True when this build can run the net policy (nets/ compiled in).
bool net_policy_built();

}  // namespace sp::app
