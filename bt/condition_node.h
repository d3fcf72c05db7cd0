// Condition leaves (BT.CPP v4 condition_node.h): a check that answers SUCCESS or FAILURE in one
// tick, has no side effects and nothing to halt. SimpleConditionNode wraps a std::function
// (registerSimpleCondition). A condition returning RUNNING or IDLE is a LogicError.
#pragma once

#include <functional>

#include "bt/tree_node.h"

namespace sp::bt {

class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeType type() const final { return NodeType::Condition; }

 protected:
  void halt() final {}
  [[nodiscard]] bool mayReturnRunning() const final { return false; }
};

class SimpleConditionNode final : public ConditionNode {
 public:
  using TickFunctor = std::function<NodeStatus(TreeNode&)>;
  SimpleConditionNode(const std::string& name, const NodeConfig& config, TickFunctor tick_functor)
      : ConditionNode(name, config), tick_functor_(std::move(tick_functor)) {}

 protected:
  NodeStatus tick() override { return tick_functor_(*this); }

 private:
  TickFunctor tick_functor_;
};

}  // namespace sp::bt
