// Action leaves (BT.CPP v4 action_node.h).
//
//   SyncActionNode      finishes in one tick: tick() returns SUCCESS or FAILURE, never RUNNING
//                       (LogicError); nothing to halt.
//   StatefulActionNode  onStart() on the first tick (from IDLE), onRunning() on the following ticks
//                       while RUNNING, onHalted() when a parent halts it while RUNNING.
//   SimpleActionNode    a SyncActionNode whose tick is a std::function (registerSimpleAction).
#pragma once

#include <functional>

#include "bt/tree_node.h"

namespace sp::bt {

class ActionNodeBase : public TreeNode {
 public:
  using TreeNode::TreeNode;
  [[nodiscard]] NodeType type() const final { return NodeType::Action; }
};

class SyncActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;

 protected:
  NodeStatus tick() override = 0;
  void halt() final {}
  [[nodiscard]] bool mayReturnRunning() const final { return false; }
};

class StatefulActionNode : public ActionNodeBase {
 public:
  using ActionNodeBase::ActionNodeBase;

  virtual NodeStatus onStart() = 0;
  virtual NodeStatus onRunning() = 0;
  virtual void onHalted() = 0;

 protected:
  NodeStatus tick() final;
  void halt() final { onHalted(); }
};

class SimpleActionNode final : public SyncActionNode {
 public:
  using TickFunctor = std::function<NodeStatus(TreeNode&)>;
  SimpleActionNode(const std::string& name, const NodeConfig& config, TickFunctor tick_functor)
      : SyncActionNode(name, config), tick_functor_(std::move(tick_functor)) {}

 protected:
  NodeStatus tick() override;

 private:
  TickFunctor tick_functor_;
};

}  // namespace sp::bt
