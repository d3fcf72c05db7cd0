#include "runtime/loop_nodes.h"

#include <string>

#include "runtime/control_loop.h"
#include "supervisor/takeover_state_machine.h"

namespace sp::rt {

namespace {

using bt::NodeStatus;

NodeStatus ok(bool b) { return b ? NodeStatus::SUCCESS : NodeStatus::FAILURE; }

/// Ports are diagnostics for the HUD and Groot2: a tree may leave them unmapped, so a port the
/// XML does not remap is not an error here.
template <typename T>
void publish(bt::TreeNode& n, const char* port, const T& value) {
  static_cast<void>(n.setOutput(port, value));
}

struct NodeSpec {
  const char* id;
  bool condition;
  bt::PortsList ports;
  std::function<NodeStatus(ControlLoop&, bt::TreeNode&)> body;
};

std::vector<NodeSpec> node_specs() {
  return {
      {"BusHealthy", true, {}, [](ControlLoop& s, bt::TreeNode&) { return ok(s.bus_healthy()); }},
      {"CameraHealthy", true, {}, [](ControlLoop& s, bt::TreeNode&) { return ok(s.camera_healthy()); }},
      {"CameraFrameReady", true, {}, [](ControlLoop& s, bt::TreeNode&) { return ok(s.camera_frame_ready()); }},
      {"SystemEngaged", true, {}, [](ControlLoop& s, bt::TreeNode&) { return ok(s.system_engaged()); }},
      {"MinimalRiskActive", true, {}, [](ControlLoop& s, bt::TreeNode&) { return ok(s.minimal_risk_active()); }},
      {"SenseVehicle", false, {}, [](ControlLoop& s, bt::TreeNode&) {
         s.sense();
         return NodeStatus::SUCCESS;
       }},
      {"RunSpeedNet", false, {bt::OutputPort<double>("target_speed_mps", "speed policy output")},
       [](ControlLoop& s, bt::TreeNode& n) {
         publish(n, "target_speed_mps", s.run_speed_policy());
         return NodeStatus::SUCCESS;
       }},
      {"RunLateralNet", false, {bt::OutputPort<double>("curvature_1pm", "lateral policy output")},
       [](ControlLoop& s, bt::TreeNode& n) {
         publish(n, "curvature_1pm", s.run_lateral_policy());
         return NodeStatus::SUCCESS;
       }},
      // The outputs stay in the loop's inputs with their stamps: holding them is doing nothing
      // (the supervisor's network watchdog judges their age).
      {"HoldNetOutputs", false, {}, [](ControlLoop&, bt::TreeNode&) { return NodeStatus::SUCCESS; }},
      {"Supervise", false, {bt::OutputPort<std::string>("state", "supervisor state after this tick")},
       [](ControlLoop& s, bt::TreeNode& n) {
         publish(n, "state", std::string(sup::state_name(s.supervise())));
         return NodeStatus::SUCCESS;
       }},
      {"SpeedControl", false, {bt::OutputPort<double>("accel_mps2", "proposed acceleration")},
       [](ControlLoop& s, bt::TreeNode& n) {
         publish(n, "accel_mps2", s.control_speed());
         return NodeStatus::SUCCESS;
       }},
      {"LateralControl", false, {bt::OutputPort<double>("curvature_1pm", "proposed curvature")},
       [](ControlLoop& s, bt::TreeNode& n) {
         publish(n, "curvature_1pm", s.control_lateral());
         return NodeStatus::SUCCESS;
       }},
      {"RequestTakeover", false, {}, [](ControlLoop& s, bt::TreeNode&) {
         s.request_takeover();
         return NodeStatus::SUCCESS;
       }},
      {"OperatorDrives", false, {}, [](ControlLoop& s, bt::TreeNode&) {
         s.release_controls();
         return NodeStatus::SUCCESS;
       }},
      {"Actuate", false, {}, [](ControlLoop& s, bt::TreeNode&) {
         s.actuate();
         return NodeStatus::SUCCESS;
       }},
  };
}

void register_with(bt::BehaviorTreeFactory& factory, ControlLoop* loop) {
  for (NodeSpec& spec : node_specs()) {
    auto body = spec.body;
    const bool condition = spec.condition;
    auto tick = [loop, body, condition](bt::TreeNode& n) {
      if (loop == nullptr) return condition ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
      return body(*loop, n);
    };
    if (spec.condition) factory.registerSimpleCondition(spec.id, tick, spec.ports);
    else factory.registerSimpleAction(spec.id, tick, spec.ports);
  }
}

}  // namespace

void register_loop_nodes(bt::BehaviorTreeFactory& factory, ControlLoop& loop) { register_with(factory, &loop); }

void register_loop_node_models(bt::BehaviorTreeFactory& factory) { register_with(factory, nullptr); }

}  // namespace sp::rt
