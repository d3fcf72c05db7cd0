#include "bt/tree_node.h"

#include <cassert>

namespace sp::bt {

TreeNode::TreeNode(std::string name, NodeConfig config)
    : name_(std::move(name)), config_(std::move(config)) {
  if (!config_.blackboard) config_.blackboard = Blackboard::create();
}

NodeStatus TreeNode::executeTick() {
  const std::optional<NodeStatus> precondition = checkPreConditions();
  NodeStatus result = NodeStatus::IDLE;
  if (precondition) {
    result = *precondition;
  } else {
    result = tick();
    if (result == NodeStatus::IDLE) {
      throw LogicError(fullPath() + " (" + registrationName() + "): tick() returned IDLE");
    }
    if (result == NodeStatus::RUNNING && !mayReturnRunning()) {
      throw LogicError(fullPath() + " (" + registrationName() + "): a " +
                       std::string(toStr(type())) +
                       " that must finish in one tick returned RUNNING");
    }
  }
  if (isStatusCompleted(result)) checkPostConditions(result);
  // A node skipped by a pre-condition stays IDLE (BT.CPP); parents see SKIPPED.
  if (!(precondition && result == NodeStatus::SKIPPED)) status_ = result;
  last_tick_status_ = result;
  if (config_.context != nullptr) last_tick_seq_ = ++config_.context->tick_seq;
  return result;
}

void TreeNode::haltNode() {
  if (status_ == NodeStatus::RUNNING) {
    halt();
    status_ = NodeStatus::IDLE;
    runCondition(config_.post_conditions[static_cast<std::size_t>(PostCond::ON_HALTED)],
                 kPostCondAttributes[static_cast<std::size_t>(PostCond::ON_HALTED)]);
  }
  status_ = NodeStatus::IDLE;
}

bool TreeNode::evaluateCondition(const Script& script, std::string_view attribute) {
  try {
    return script.evaluate(*config_.blackboard, scriptingEnums()).toBool();
  } catch (const RuntimeError& e) {
    throw RuntimeError(fullPath() + ": " + std::string(attribute) + ": " + e.what());
  }
}

void TreeNode::runCondition(const std::optional<Script>& script, std::string_view attribute) {
  if (!script) return;
  try {
    static_cast<void>(script->evaluate(*config_.blackboard, scriptingEnums()));
  } catch (const RuntimeError& e) {
    throw RuntimeError(fullPath() + ": " + std::string(attribute) + ": " + e.what());
  }
}

std::optional<NodeStatus> TreeNode::checkPreConditions() {
  for (std::size_t index = 0; index < static_cast<std::size_t>(PreCond::COUNT_); ++index) {
    const std::optional<Script>& script = config_.pre_conditions[index];
    if (!script) continue;
    const auto which = static_cast<PreCond>(index);
    const std::string_view attribute = kPreCondAttributes[index];
    if (status_ == NodeStatus::IDLE || status_ == NodeStatus::SKIPPED) {
      if (evaluateCondition(*script, attribute)) {
        if (which == PreCond::FAILURE_IF) return NodeStatus::FAILURE;
        if (which == PreCond::SUCCESS_IF) return NodeStatus::SUCCESS;
        if (which == PreCond::SKIP_IF) return NodeStatus::SKIPPED;
      } else if (which == PreCond::WHILE_TRUE) {
        return NodeStatus::SKIPPED;
      }
    } else if (status_ == NodeStatus::RUNNING && which == PreCond::WHILE_TRUE &&
               !evaluateCondition(*script, attribute)) {
      haltNode();
      return NodeStatus::SKIPPED;
    }
  }
  return std::nullopt;
}

void TreeNode::checkPostConditions(NodeStatus status) {
  const auto run = [this](PostCond which) {
    const auto index = static_cast<std::size_t>(which);
    runCondition(config_.post_conditions[index], kPostCondAttributes[index]);
  };
  if (status == NodeStatus::SUCCESS) run(PostCond::ON_SUCCESS);
  if (status == NodeStatus::FAILURE) run(PostCond::ON_FAILURE);
  run(PostCond::ALWAYS);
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
