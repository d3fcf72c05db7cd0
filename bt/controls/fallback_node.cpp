#include "bt/controls/fallback_node.h"

namespace sp::bt {

NodeStatus FallbackNode::tick() {
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);

  while (current_child_ < childrenCount()) {
    const NodeStatus child_status = children()[current_child_]->executeTick();
    all_skipped_ = all_skipped_ && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        haltChildren();
        current_child_ = 0;
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:  // executeTick() never returns IDLE
        ++current_child_;
        break;
    }
  }
  haltChildren();
  current_child_ = 0;
  return all_skipped_ ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

void FallbackNode::halt() {
  current_child_ = 0;
  ControlNode::halt();
}

}  // namespace sp::bt
