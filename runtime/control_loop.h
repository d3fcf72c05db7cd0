// The one control loop: sense -> policies -> supervisor -> controllers -> gate -> actuate, one
// tick per physics step, orchestrated by the behavior tree (assets/trees/demo.xml, nodes in
// loop_nodes.h). Every command drives through it: demo, endurance (direct or over CAN), the
// fault matrix, `drive` on the real car and replay (which runs its ControlCore).
//
//   sense         VehiclePort::sense(): vehicle signals, operator, bus health, localisation
//                 and, at the camera rate, a frame (metadata: sequence, stamp, content hash);
//                 the map's zone cap, curve ahead and lane follower at the localised pose
//   policies      SpeedPolicy / LateralPolicy on a new frame; outputs held with their stamps
//   supervise     Supervisor::step
//   who drives    the tree's choice: system drives (controllers), minimal-risk stop
//                 (controllers on the forced profile + takeover request) or operator drives
//                 (controllers released, no axis enabled)
//   actuate       Supervisor::gate, then VehiclePort::actuate with the enabled axes
// Every tick ends with a TickRecord handed to the observer (run log, HUD, endurance figures).
//
// Contract: tick() runs exactly one control tick; it throws std::logic_error when the tree did
// not reach Actuate (a tree file error, not a runtime condition). Deterministic: time comes from
// the port, randomness from the port's seeds. The constructor throws on a bad LoopConfig,
// controller file or tree file (file and line in the message). The input hook (fault
// injection) edits the supervisor's input of the tick (a copy, just before Supervise), as a
// faulty sensor or network would deliver it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bt/behavior_tree.h"
#include "common/clock.h"
#include "runtime/control_core.h"
#include "runtime/loop_config.h"
#include "runtime/map_view.h"
#include "runtime/policy.h"
#include "runtime/vehicle_port.h"

namespace sp::rt {

struct TickRecord {
  const TickInputs* inputs = nullptr;
  const TickOutputs* outputs = nullptr;
  const Actuation* actuation = nullptr;
  const VehicleSample* sample = nullptr;
  bool new_frame = false;
};

struct Policies {
  std::unique_ptr<SpeedPolicy> speed;
  std::unique_ptr<LateralPolicy> lateral;
};

class ControlLoop {
 public:
  using InputHook = std::function<void(sup::SupervisorInput&)>;

  /// `port` and `map` (may be null: no map) must outlive the loop.
  ControlLoop(const LoopConfig& config, VehiclePort& port, Policies policies, const MapView* map = nullptr);
  ~ControlLoop();
  ControlLoop(const ControlLoop&) = delete;
  ControlLoop& operator=(const ControlLoop&) = delete;

  /// One control tick: the tree runs the stages below in order.
  const TickRecord& tick();

  // --- stages (called by the tree's nodes) --------------------------------------------
  void sense();
  [[nodiscard]] bool camera_frame_ready() const { return new_frame_ && !frame_.image.empty(); }
  [[nodiscard]] bool bus_healthy() const;
  [[nodiscard]] bool camera_healthy() const;
  double run_speed_policy();
  double run_lateral_policy();
  sup::State supervise();
  [[nodiscard]] bool system_engaged() const;       ///< Engaged or Overriding
  [[nodiscard]] bool minimal_risk_active() const;  ///< SoftDisabling or MinimalRiskStop
  double control_speed();
  double control_lateral();
  void request_takeover() { takeover_requested_ = true; }
  void release_controls();
  void actuate();

  // --- inspection ---------------------------------------------------------------------
  void set_input_hook(InputHook hook) { hook_ = std::move(hook); }
  void set_observer(std::function<void(const TickRecord&)> observer) { observer_ = std::move(observer); }
  [[nodiscard]] const TickInputs& inputs() const { return in_; }
  [[nodiscard]] const TickOutputs& outputs() const { return core_.outputs(); }
  [[nodiscard]] const Actuation& actuation() const { return actuation_; }
  [[nodiscard]] const VehicleSample& sample() const { return sample_; }
  [[nodiscard]] const sup::Supervisor& supervisor() const { return core_.supervisor(); }
  [[nodiscard]] const CameraFrame& frame() const { return frame_; }
  [[nodiscard]] const SpeedPolicy& speed_policy() const { return *policies_.speed; }
  [[nodiscard]] const LateralPolicy& lateral_policy() const { return *policies_.lateral; }
  [[nodiscard]] const bt::Tree& tree() const { return tree_; }
  /// "who_drives: system_drives | networks: camera_tick" (the Fallbacks' chosen children).
  [[nodiscard]] std::string active_branch() const;
  [[nodiscard]] const LoopConfig& config() const { return config_; }
  [[nodiscard]] VehiclePort& port() { return port_; }

 private:
  [[nodiscard]] PolicyContext policy_context() const;

  LoopConfig config_;
  VehiclePort& port_;
  Policies policies_;
  const MapView* map_;
  ControlCore core_;
  /// The tree's clock: the time of the last sample (the port owns time).
  struct SampleClock final : Clock {
    [[nodiscard]] double now_s() const override { return t_s; }
    double t_s = 0.0;
  } clock_;
  bt::BehaviorTreeFactory factory_;
  bt::Tree tree_;
  TickInputs raw_;  ///< as sensed, with the held policy outputs (persists across ticks)
  TickInputs in_;   ///< what the supervisor and controllers read this tick (raw_ + hook)
  VehicleSample sample_;
  CameraFrame frame_;
  Actuation actuation_;
  TickRecord record_;
  std::uint64_t ticks_ = 0;
  bool new_frame_ = false;
  bool actuated_ = false;
  bool takeover_requested_ = false;
  double last_policy_t_s_ = 0.0;
  bool policy_ran_ = false;
  InputHook hook_;
  std::function<void(const TickRecord&)> observer_;
};

}  // namespace sp::rt
