// One simulated run wired from the command-line vocabulary: the simulated car (SimCar), the
// vehicle port (in-process, or behind the CAN link with --over-can), the track as the map,
// the policies (the shipped networks or the privileged oracle) and the one control loop. One
// place, so demo, endurance, record --policy net, the fault matrix, tests and benches wire the
// same thing.
//
// Contract: the constructor throws std::invalid_argument for an unknown policy or camera kind
// and std::runtime_error when the net policy is asked for but unavailable (built without nets,
// or the model files are missing), naming what is missing; a bad tree, controller or DBC file
// throws with its file and line. tick() is ControlLoop::tick().
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "runtime/control_loop.h"
#include "runtime/sim/can_sim_vehicle.h"
#include "runtime/sim/sim_car.h"
#include "runtime/sim/sim_vehicle.h"
#include "runtime/sim/track_map.h"

namespace sp::rt {

struct SimRunOptions {
  std::string policy = "oracle";     ///< "oracle" (privileged expert) or "net" (shipped models)
  bool lateral_net = true;           ///< false: lateral from the oracle even with --policy net
  bool speed_net = true;             ///< false: target speed from the oracle even with --policy net
  std::string style = "normal";      ///< expert style behind the oracle
  std::uint64_t seed = 1;            ///< the scenario's and the camera's seed
  std::string models_dir = "assets/models";
  std::string speed_model = "speednet";      ///< under models_dir, or a path with a '/'
  std::string lateral_model = "lateralnet";
  bool explain = false;                      ///< compute VisualBackProp masks (HUD)
  /// "forward": the simulator's forward camera renderer (appearance randomized per lap);
  /// "chase": the cheap top-down chase view (tests of the loop that do not need pixels).
  std::string camera = "forward";
  bool over_can = false;                     ///< the car behind the CAN link (virtual bus)
  std::string dbc_file = "assets/can/speedpilot.dbc";
  SimCarConfig car;                          ///< car.sim.seed is replaced by seed
  LoopConfig loop;
  std::optional<ScriptedOverride> script;    ///< the operator's scripted override
  /// Wraps the lateral policy (fault injection: a wrong steering network), or null.
  std::function<std::unique_ptr<LateralPolicy>(std::unique_ptr<LateralPolicy>, const sim::SimSession&)>
      wrap_lateral;
  /// Wraps the speed policy (a wrong speed network: tests of what the run reports), or null.
  std::function<std::unique_ptr<SpeedPolicy>(std::unique_ptr<SpeedPolicy>, const sim::SimSession&)> wrap_speed;
};

class SimRun {
 public:
  SimRun(const sim::Track& track, const SimRunOptions& options);  ///< track outlives the run
  ~SimRun();

  const TickRecord& tick() { return loop_->tick(); }

  [[nodiscard]] ControlLoop& loop() { return *loop_; }
  [[nodiscard]] const ControlLoop& loop() const { return *loop_; }
  [[nodiscard]] SimCar& car() { return *car_; }
  [[nodiscard]] const SimCar& car() const { return *car_; }
  [[nodiscard]] sim::SimSession& session() { return car_->session(); }
  [[nodiscard]] const sim::SimSession& session() const { return car_->session(); }
  [[nodiscard]] Operator& op() { return car_->operator_model(); }
  /// The CAN link (nullptr when in-process).
  [[nodiscard]] CanSimVehicle* can() { return can_.get(); }
  [[nodiscard]] const SimRunOptions& options() const { return options_; }
  /// The policy name for reports: "net", "oracle", "net (lateral: oracle)", ...
  [[nodiscard]] std::string policy_name() const;

 private:
  SimRunOptions options_;
  TrackMap map_;
  std::unique_ptr<SimCar> car_;
  std::unique_ptr<SimVehicle> direct_;
  std::unique_ptr<CanSimVehicle> can_;
  std::unique_ptr<ControlLoop> loop_;
};

/// True when this build can run the net policy (nets/ compiled in).
bool net_policy_built();

}  // namespace sp::rt
