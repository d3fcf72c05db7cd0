#include "app/stack/stack_nodes.h"

#include <string>

#include "app/stack/driving_stack.h"
#include "supervisor/takeover_state_machine.h"

namespace sp::app {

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
  std::function<NodeStatus(DrivingStack&, bt::TreeNode&)> body;
};

std::vector<NodeSpec> node_specs() {
  return {
      {"BusHealthy", true, {}, [](DrivingStack& s, bt::TreeNode&) { return ok(s.bus_healthy()); }},
      {"CameraHealthy", true, {}, [](DrivingStack& s, bt::TreeNode&) { return ok(s.camera_healthy()); }},
      {"CameraFrameReady", true, {}, [](DrivingStack& s, bt::TreeNode&) { return ok(s.camera_frame_ready()); }},
      {"SystemInControl", true, {}, [](DrivingStack& s, bt::TreeNode&) { return ok(s.system_in_control()); }},
      {"OperatorOverride", true, {}, [](DrivingStack& s, bt::TreeNode&) { return ok(s.operator_override()); }},
      {"SenseVehicle", false, {}, [](DrivingStack& s, bt::TreeNode&) {
         s.sense();
         return NodeStatus::SUCCESS;
       }},
      {"RunSpeedNet", false, {bt::OutputPort<double>("target_speed_mps", "speed policy output")},
       [](DrivingStack& s, bt::TreeNode& n) {
         publish(n, "target_speed_mps", s.run_speed_policy());
         return NodeStatus::SUCCESS;
       }},
      {"RunLateralNet", false, {bt::OutputPort<double>("curvature_1pm", "lateral policy output")},
       [](DrivingStack& s, bt::TreeNode& n) {
         publish(n, "curvature_1pm", s.run_lateral_policy());
         return NodeStatus::SUCCESS;
       }},
      {"HoldNetOutputs", false, {}, [](DrivingStack& s, bt::TreeNode&) {
         s.hold_policy_outputs();
         return NodeStatus::SUCCESS;
       }},
      {"Supervise", false, {bt::OutputPort<std::string>("state", "supervisor state after this tick")},
       [](DrivingStack& s, bt::TreeNode& n) {
         publish(n, "state", std::string(sup::state_name(s.supervise())));
         return NodeStatus::SUCCESS;
       }},
      {"SpeedControl", false, {bt::OutputPort<double>("accel_mps2", "proposed acceleration")},
       [](DrivingStack& s, bt::TreeNode& n) {
         publish(n, "accel_mps2", s.control_speed());
         return NodeStatus::SUCCESS;
       }},
      {"LateralControl", false, {bt::OutputPort<double>("curvature_1pm", "proposed curvature")},
       [](DrivingStack& s, bt::TreeNode& n) {
         publish(n, "curvature_1pm", s.control_lateral());
         return NodeStatus::SUCCESS;
       }},
      {"OperatorDrives", false, {}, [](DrivingStack& s, bt::TreeNode&) {
         s.operator_drives();
         return NodeStatus::SUCCESS;
       }},
      {"Actuate", false, {}, [](DrivingStack& s, bt::TreeNode&) {
         s.actuate();
         return NodeStatus::SUCCESS;
       }},
  };
}

void register_with(bt::BehaviorTreeFactory& factory, DrivingStack* stack) {
  for (NodeSpec& spec : node_specs()) {
    auto body = spec.body;
    const bool condition = spec.condition;
    auto tick = [stack, body, condition](bt::TreeNode& n) {
      if (stack == nullptr) return condition ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
      return body(*stack, n);
    };
    if (spec.condition) factory.registerSimpleCondition(spec.id, tick, spec.ports);
    else factory.registerSimpleAction(spec.id, tick, spec.ports);
  }
}

}  // namespace

void register_stack_nodes(bt::BehaviorTreeFactory& factory, DrivingStack& stack) { register_with(factory, &stack); }

void register_stack_node_models(bt::BehaviorTreeFactory& factory) { register_with(factory, nullptr); }

}  // namespace sp::app
