#include "runtime/sim/sim_run.h"

#include <stdexcept>

#include "runtime/sim/forward_camera.h"
#include "runtime/sim/oracle_policy.h"
#ifdef SPEEDPILOT_RUNTIME_HAS_NETS
#include "runtime/net_policy.h"
#endif
#include "track_sim/rng.h"

namespace sp::rt {
namespace {

// A model name without a '/' lives in models_dir; anything else is a path as given.
[[maybe_unused]] std::string model_path(const std::string& dir, const std::string& model) {
  return model.find('/') == std::string::npos ? dir + "/" + model : model;
}

std::unique_ptr<SimCamera> make_camera(const sim::Track& track, const SimRunOptions& o) {
  const std::uint64_t camera_seed = sim::mix_seed(o.seed, 0xCA3E7Aull);
  if (o.camera == "forward") return std::make_unique<ForwardCamera>(track, camera_seed);
  if (o.camera == "chase") {
    ChaseMapCameraConfig cam;
    cam.seed = camera_seed;
    return std::make_unique<ChaseMapCamera>(track, cam);
  }
  throw std::invalid_argument("unknown camera '" + o.camera + "' (forward or chase)");
}

Policies make_policies(const sim::SimSession& session, const SimRunOptions& o) {
  Policies p;
  const sim::DriverStyle& style = sim::driver_style(o.style);
  if (o.policy == "oracle") {
    p.speed = std::make_unique<OracleSpeedPolicy>(session, style);
    p.lateral = std::make_unique<OracleLateralPolicy>(session, style);
  } else if (o.policy == "net") {
#ifdef SPEEDPILOT_RUNTIME_HAS_NETS
    if (o.speed_net) p.speed = std::make_unique<NetSpeedPolicy>(model_path(o.models_dir, o.speed_model), o.explain);
    else p.speed = std::make_unique<OracleSpeedPolicy>(session, style);
    if (o.lateral_net) p.lateral = std::make_unique<NetLateralPolicy>(model_path(o.models_dir, o.lateral_model));
    else p.lateral = std::make_unique<OracleLateralPolicy>(session, style);
#else
    throw std::runtime_error("--policy net: this build has no networks (configure with -DSPEEDPILOT_BUILD_NETS=ON)");
#endif
  } else {
    throw std::invalid_argument("unknown policy '" + o.policy + "' (net or oracle)");
  }
  return p;
}

}  // namespace

#ifdef SPEEDPILOT_RUNTIME_HAS_NETS
bool net_policy_built() { return true; }
#else
bool net_policy_built() { return false; }
#endif

SimRun::SimRun(const sim::Track& track, const SimRunOptions& options) : options_(options), map_(track) {
  SimCarConfig cc = options_.car;
  cc.sim.seed = options_.seed;
  car_ = std::make_unique<SimCar>(track, cc, make_camera(track, options_), options_.script);
  VehiclePort* port = nullptr;
  if (options_.over_can) {
    can_ = std::make_unique<CanSimVehicle>(*car_, options_.dbc_file);
    port = can_.get();
  } else {
    direct_ = std::make_unique<SimVehicle>(*car_);
    port = direct_.get();
  }
  LoopConfig lc = options_.loop;
  lc.first_policy_dt_s = cc.sim.physics_dt_s * cc.camera_period_steps;
  Policies policies = make_policies(car_->session(), options_);
  if (options_.wrap_lateral) policies.lateral = options_.wrap_lateral(std::move(policies.lateral), car_->session());
  if (options_.wrap_speed) policies.speed = options_.wrap_speed(std::move(policies.speed), car_->session());
  loop_ = std::make_unique<ControlLoop>(lc, *port, std::move(policies), &map_);
}

SimRun::~SimRun() = default;

std::string SimRun::policy_name() const {
  std::string p = options_.policy;
  if (options_.policy == "net" && !options_.lateral_net) p += " (lateral: oracle)";
  if (options_.policy == "net" && !options_.speed_net) p += " (speed: oracle)";
  if (options_.over_can) p += " over CAN";
  return p;
}

}  // namespace sp::rt
