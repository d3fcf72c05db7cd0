#include "bt/controls/if_then_else_node.h"

namespace sp::bt {

NodeStatus IfThenElseNode::tick() {
  const std::size_t children_count = childrenCount();
  if (children_count != 2 && children_count != 3) {
    throw LogicError(fullPath() + ": IfThenElse needs 2 or 3 children");
  }
  setStatus(NodeStatus::RUNNING);

  if (branch_ == 0) {
    const NodeStatus condition = children()[0]->executeTick();
    switch (condition) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        branch_ = 1;
        break;
      case NodeStatus::FAILURE:
        if (children_count == 2) {
          haltChildren();
          return NodeStatus::FAILURE;
        }
        branch_ = 2;
        break;
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:
        haltChildren();
        return NodeStatus::SKIPPED;
    }
  }
  const NodeStatus result = children()[branch_]->executeTick();
  if (result == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  haltChildren();
  branch_ = 0;
  return result;
}

void IfThenElseNode::halt() {
  branch_ = 0;
  ControlNode::halt();
}

}  // namespace sp::bt
