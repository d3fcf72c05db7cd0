// ForceSuccess (BT.CPP v4): a completed child (SUCCESS or FAILURE) makes it SUCCESS;
// RUNNING and SKIPPED pass through. The child is reset when it completes.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class ForceSuccessNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    if (child_status == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    resetChild();
    return child_status == NodeStatus::SKIPPED ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
  }
};

}  // namespace sp::bt
