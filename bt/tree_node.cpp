#include "bt/tree_node.h"

#include <cassert>

namespace sp::bt {

TreeNode::TreeNode(std::string name, NodeConfig config)
    : name_(std::move(name)), config_(std::move(config)) {
  if (!config_.blackboard) config_.blackboard = Blackboard::create();
}

NodeStatus TreeNode::executeTick() {
  const NodeStatus result = tick();
  if (result == NodeStatus::IDLE) {
    throw LogicError(fullPath() + " (" + registrationName() + "): tick() returned IDLE");
  }
  if (result == NodeStatus::RUNNING && !mayReturnRunning()) {
    throw LogicError(fullPath() + " (" + registrationName() + "): a " +
                     std::string(toStr(type())) + " that must finish in one tick returned RUNNING");
  }
  status_ = result;
  last_tick_status_ = result;
  if (config_.context != nullptr) last_tick_seq_ = ++config_.context->tick_seq;
  return result;
}

void TreeNode::haltNode() {
  if (status_ == NodeStatus::RUNNING) halt();
  status_ = NodeStatus::IDLE;
}

const sp::Clock& TreeNode::clock() const {
  if (config_.context == nullptr || config_.context->clock == nullptr) {
    throw LogicError(fullPath() + ": node has no clock (build trees with BehaviorTreeFactory)");
  }
  return *config_.context->clock;
}

Expected<std::string> TreeNode::getRawPortValue(const std::string& port) const {
  if (const auto it = config_.input_ports.find(port); it != config_.input_ports.end()) {
    return it->second;
  }
  const auto declared = config_.ports.find(port);
  if (declared == config_.ports.end()) {
    return unexpected(fullPath() + ": port '" + port + "' is not declared by " +
                      registrationName());
  }
  if (declared->second.direction == PortDirection::OUTPUT) {
    return unexpected(fullPath() + ": port '" + port + "' is an output port");
  }
  if (!declared->second.default_value) {
    return unexpected(fullPath() + ": input port '" + port + "' is not set and has no default");
  }
  return *declared->second.default_value;
}

std::string TreeNode::resolveKey(const std::string& pointer, const std::string& port) {
  return pointer == "=" ? port : pointer;
}

}  // namespace sp::bt
