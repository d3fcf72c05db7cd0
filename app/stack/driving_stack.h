// The closed-loop driving stack: the simulated car, the camera, the policies, the supervisor
// and the controllers, orchestrated once per physics step by the behavior tree
// (assets/trees/demo.xml, nodes in stack_nodes.h).
//
//   sense         vehicle state, obstacle distance (World::obstacle_ahead), zone cap and the
//                 curvature ahead, operator input, bus health; a camera frame every
//                 camera_period_steps (metadata: sequence, stamp, content hash)
//   policies      SpeedPolicy / LateralPolicy on a new frame; outputs held with their stamps
//   supervise     Supervisor::step          control   SpeedController + limit_curvature
//   actuate       Supervisor::gate, the operator's passthrough, SimSession::step
// Supervisor events become lap events (lap_events.h). Every tick ends with a TickRecord handed
// to the observer (the run log).
//
// Contract: tick() runs exactly one physics step; it throws std::logic_error when the tree did
// not reach Actuate (a tree file error, not a runtime condition). Deterministic: time comes from
// the session's SimClock, randomness from seeds. The constructor throws on a bad StackConfig,
// controller file or tree file (file and line in the message).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bt/behavior_tree.h"
#include "app/stack/control_core.h"
#include "app/stack/operator.h"
#include "app/stack/policy.h"
#include "app/stack/sim_camera.h"
#include "app/stack/stack_config.h"
#include "supervisor/speed_caps.h"
#include "track_sim/sim_session.h"

namespace sp::app {

struct TickRecord {
  const TickInputs* inputs = nullptr;
  const TickOutputs* outputs = nullptr;
  const sim::StepResult* step = nullptr;
  double ego_s_m = 0.0;          ///< after the step
  bool new_frame = false;
  std::vector<sim::LapEvent> lap_events;  ///< added to the lap this tick
};

struct StackParts {
  std::unique_ptr<SimCamera> camera;
  std::unique_ptr<SpeedPolicy> speed;
  std::unique_ptr<LateralPolicy> lateral;
  OperatorConfig op;
};

class DrivingStack {
 public:
  DrivingStack(const sim::Track& track, const sim::SimConfig& sim_config, const StackConfig& config,
               StackParts parts);
  ~DrivingStack();

  /// One physics step: the tree runs the stages below in order.
  const sim::StepResult& tick();

  // --- stages (called by the tree's nodes) --------------------------------------------
  void sense();
  [[nodiscard]] bool camera_frame_ready() const { return new_frame_ && !frame_.empty(); }
  [[nodiscard]] bool bus_healthy() const;
  [[nodiscard]] bool camera_healthy() const;
  double run_speed_policy();
  double run_lateral_policy();
  void hold_policy_outputs() {}
  sup::State supervise();
  [[nodiscard]] bool system_in_control() const { return core_.outputs().decision.active; }
  [[nodiscard]] bool operator_override() const;
  double control_speed();
  double control_lateral();
  void operator_drives();
  void actuate();

  // --- inspection ---------------------------------------------------------------------
  [[nodiscard]] sim::SimSession& session() { return session_; }
  [[nodiscard]] const sim::SimSession& session() const { return session_; }
  [[nodiscard]] Operator& op() { return operator_; }
  [[nodiscard]] const TickInputs& inputs() const { return in_; }
  [[nodiscard]] const TickOutputs& outputs() const { return core_.outputs(); }
  [[nodiscard]] const sup::Supervisor& supervisor() const { return core_.supervisor(); }
  [[nodiscard]] const cv::Mat& frame() const { return frame_; }
  [[nodiscard]] const SpeedPolicy& speed_policy() const { return *parts_.speed; }
  [[nodiscard]] const bt::Tree& tree() const { return tree_; }
  /// "who_drives: system_drives | networks: camera_tick" (the Fallbacks' chosen children).
  [[nodiscard]] std::string active_branch() const;
  [[nodiscard]] const StackConfig& config() const { return config_; }
  void set_observer(std::function<void(const TickRecord&)> observer) { observer_ = std::move(observer); }

 private:
  [[nodiscard]] sup::CurvaturePreview curvature_ahead(double s_m, double speed_mps) const;
  PolicyContext policy_context() const;

  const sim::Track& track_;
  StackConfig config_;
  sim::SimSession session_;
  StackParts parts_;
  Operator operator_;
  ControlCore core_;
  bt::BehaviorTreeFactory factory_;
  bt::Tree tree_;
  TickInputs in_;
  sim::StepResult step_;
  cv::Mat frame_;
  std::uint64_t frame_seq_ = 0;
  bool new_frame_ = false;
  bool actuated_ = false;
  double last_policy_t_s_ = 0.0;
  bool was_inside_stop_ = false;
  std::vector<sim::LapEvent> tick_events_;
  std::function<void(const TickRecord&)> observer_;
};

}  // namespace sp::app
