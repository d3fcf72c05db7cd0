// Inverter (BT.CPP v4): SUCCESS <-> FAILURE; RUNNING and SKIPPED pass through.
// A completed child is reset before the inverted status is returned.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    switch (child_status) {
      case NodeStatus::SUCCESS:
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::FAILURE:
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::RUNNING:
      case NodeStatus::IDLE:
        break;
    }
    return NodeStatus::RUNNING;
  }
};

}  // namespace sp::bt
