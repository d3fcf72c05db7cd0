#include "bt/actions/script_nodes.h"

namespace sp::bt {

namespace detail {

const Script& ScriptPort::get(const TreeNode& node) {
  const Expected<std::string> text = node.getInput<std::string>(port_);
  if (!text) throw RuntimeError(text.error());
  if (!script_ || script_->source() != *text) {
    Expected<Script> parsed = Script::parse(*text);
    if (!parsed) {
      throw RuntimeError(node.fullPath() + ": port '" + port_ + "': script error at " +
                         parsed.error());
    }
    script_ = std::move(parsed).value();
  }
  return *script_;
}

std::pair<std::string, PortInfo> scriptPort(std::string_view name, std::string_view description) {
  auto port = InputPort<std::string>(name, description);
  port.second.check_literal = [](std::string_view text) -> std::string {
    const Expected<Script> parsed = Script::parse(text);
    return parsed ? std::string() : "script error at " + parsed.error();
  };
  return port;
}

}  // namespace detail

ScriptNode::ScriptNode(const std::string& name, const NodeConfig& config)
    : SyncActionNode(name, config) {}

NodeStatus ScriptNode::tick() {
  static_cast<void>(code_.get(*this).evaluate(*blackboard(), scriptingEnums()));
  return NodeStatus::SUCCESS;
}

ScriptCondition::ScriptCondition(const std::string& name, const NodeConfig& config)
    : ConditionNode(name, config) {}

NodeStatus ScriptCondition::tick() {
  const ScriptValue value = code_.get(*this).evaluate(*blackboard(), scriptingEnums());
  return value.toBool() ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
}

PreconditionNode::PreconditionNode(const std::string& name, const NodeConfig& config)
    : DecoratorNode(name, config) {}

NodeStatus PreconditionNode::tick() {
  const NodeStatus otherwise = requireInput<NodeStatus>("else");
  if (!child_running_) {
    const ScriptValue value = condition_.get(*this).evaluate(*blackboard(), scriptingEnums());
    if (!value.toBool()) return otherwise;
  }
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child()->executeTick();
  child_running_ = child_status == NodeStatus::RUNNING;
  if (isStatusCompleted(child_status)) resetChild();
  return child_status;
}

}  // namespace sp::bt
