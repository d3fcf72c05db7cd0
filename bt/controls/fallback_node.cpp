#include "bt/controls/fallback_node.h"

namespace sp::bt {

NodeStatus FallbackNode::tick() {
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);

  while (current_child_ < childrenCount()) {
    TreeNode* child = children()[current_child_];
    const NodeStatus previous = child->status();
    const NodeStatus child_status = child->executeTick();
    all_skipped_ = all_skipped_ && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        haltChildren();
        current_child_ = 0;
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        ++current_child_;
        // AsyncFallback: yield (RUNNING) after a child that finished in the tick it started
        if (async_ && previous == NodeStatus::IDLE && current_child_ < childrenCount()) {
          return NodeStatus::RUNNING;
        }
        break;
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
