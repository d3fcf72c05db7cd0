#include "bt/controls/sequence_with_memory_node.h"

namespace sp::bt {

NodeStatus SequenceWithMemoryNode::tick() {
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);

  while (current_child_ < childrenCount()) {
    const NodeStatus child_status = children()[current_child_]->executeTick();
    all_skipped_ = all_skipped_ && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        haltChildren();  // statuses back to IDLE; the index is the memory
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:  // executeTick() never returns IDLE
        ++current_child_;
        break;
    }
  }
  haltChildren();
  current_child_ = 0;
  return all_skipped_ ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

}  // namespace sp::bt
