#include "app/stack/stack_builder.h"

#include <stdexcept>

#include "app/stack/forward_camera.h"
#include "app/stack/oracle_policy.h"
#ifdef SPEEDPILOT_STACK_HAS_NETS
#include "app/stack/net_policy.h"
#endif
#include "track_sim/rng.h"

namespace sp::app {
namespace {
// A model name without a '/' lives in models_dir; anything else is a path as given.
[[maybe_unused]] std::string model_path(const std::string& dir, const std::string& model) {
  return model.find('/') == std::string::npos ? dir + "/" + model : model;
}
}  // namespace

#ifdef SPEEDPILOT_STACK_HAS_NETS
bool net_policy_built() { return true; }
#else
bool net_policy_built() { return false; }
#endif

StackParts make_parts(const sim::Track& track, const StackOptions& options) {
  StackParts parts;
  const std::uint64_t camera_seed = sim::mix_seed(options.seed, 0xCA3E7Aull);
  if (options.camera == "forward") {
    parts.camera = std::make_unique<ForwardCamera>(track, camera_seed);
  } else if (options.camera == "chase") {
    ChaseMapCameraConfig cam;
    cam.seed = camera_seed;
    parts.camera = std::make_unique<ChaseMapCamera>(track, cam);
  } else {
    throw std::invalid_argument("unknown camera '" + options.camera + "' (forward or chase)");
  }
  parts.op = options.op;
  const sim::DriverStyle& style = sim::driver_style(options.style);
  if (options.policy == "oracle") {
    parts.speed = std::make_unique<OracleSpeedPolicy>(track, style);
    parts.lateral = std::make_unique<OracleLateralPolicy>(track, style);
  } else if (options.policy == "net") {
#ifdef SPEEDPILOT_STACK_HAS_NETS
    if (options.speed_net)
      parts.speed = std::make_unique<NetSpeedPolicy>(model_path(options.models_dir, options.speed_model), options.explain);
    else
      parts.speed = std::make_unique<OracleSpeedPolicy>(track, style);
    if (options.lateral_net)
      parts.lateral = std::make_unique<NetLateralPolicy>(model_path(options.models_dir, options.lateral_model));
    else parts.lateral = std::make_unique<OracleLateralPolicy>(track, style);
#else
    throw std::runtime_error("--policy net: this build has no networks (configure with "
                             "-DSPEEDPILOT_BUILD_NETS=ON)");
#endif
  } else {
    throw std::invalid_argument("unknown policy '" + options.policy + "' (net or oracle)");
  }
  return parts;
}

}  // namespace sp::app
