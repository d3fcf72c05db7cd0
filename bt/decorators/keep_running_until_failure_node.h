// KeepRunningUntilFailure (BT.CPP v4): child SUCCESS is reset and reported as RUNNING (the child
// runs again next tick); child FAILURE is reset and returned; RUNNING and SKIPPED pass through.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class KeepRunningUntilFailureNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    switch (child_status) {
      case NodeStatus::SUCCESS:
        resetChild();
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
      case NodeStatus::SKIPPED:
        resetChild();
        return child_status;
      case NodeStatus::RUNNING:
      case NodeStatus::IDLE:
        break;
    }
    return NodeStatus::RUNNING;
  }
};

}  // namespace sp::bt
