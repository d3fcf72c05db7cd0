// Script, ScriptCondition and Precondition (BT.CPP v4 built-ins running the scripting language of
// bt/script.h on the node's blackboard).
//
//   Script           (action)    port code: runs it, SUCCESS (an evaluation error throws
//                                RuntimeError out of the tick, like BT.CPP).
//   ScriptCondition  (condition) port code: SUCCESS if the script's value is true, else FAILURE.
//   Precondition     (decorator) ports if (script), else (status, default FAILURE): when the
//                                child is not running, `if` is evaluated; true ticks the child
//                                (and keeps ticking it while RUNNING without re-evaluating),
//                                false returns `else`.
// A literal script is parsed at load time (the error names the port and the XML line); a
// "{key}" script is read from the blackboard and parsed when it changes.
#pragma once

#include <optional>

#include "bt/action_node.h"
#include "bt/condition_node.h"
#include "bt/decorator_node.h"
#include "bt/script.h"

namespace sp::bt {

namespace detail {

/// A port holding a script, parsed once per distinct text.
class ScriptPort {
 public:
  explicit ScriptPort(std::string port) : port_(std::move(port)) {}
  const Script& get(const TreeNode& node);

 private:
  std::string port_;
  std::optional<Script> script_;
};

/// PortInfo of a script port: literals are parsed at load time.
std::pair<std::string, PortInfo> scriptPort(std::string_view name, std::string_view description);

}  // namespace detail

class ScriptNode : public SyncActionNode {
 public:
  ScriptNode(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts() {
    return {detail::scriptPort("code", "script to run (assignments, expressions)")};
  }

 protected:
  NodeStatus tick() override;

 private:
  detail::ScriptPort code_{"code"};
};

class ScriptCondition : public ConditionNode {
 public:
  ScriptCondition(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts() {
    return {detail::scriptPort("code", "script whose value is true (SUCCESS) or false")};
  }

 protected:
  NodeStatus tick() override;

 private:
  detail::ScriptPort code_{"code"};
};

class PreconditionNode : public DecoratorNode {
 public:
  PreconditionNode(const std::string& name, const NodeConfig& config);
  static PortsList providedPorts() {
    return {detail::scriptPort("if", "condition script"),
            InputPort<NodeStatus>("else", NodeStatus::FAILURE,
                                  "status returned when the condition is false")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  detail::ScriptPort condition_{"if"};
  bool child_running_ = false;
};

}  // namespace sp::bt
