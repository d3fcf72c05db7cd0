#include "bt/controls/try_catch_node.h"

namespace sp::bt {

NodeStatus TryCatchNode::tick() {
  const std::size_t children_count = childrenCount();
  const std::size_t try_count = children_count - 1;
  if (status() != NodeStatus::RUNNING) {
    skipped_ = 0;
    in_catch_ = false;
  }
  setStatus(NodeStatus::RUNNING);

  while (!in_catch_ && current_child_ < try_count) {
    switch (children()[current_child_]->executeTick()) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        haltChildren();
        current_child_ = 0;
        in_catch_ = true;
        break;
      case NodeStatus::SKIPPED:
        ++skipped_;
        ++current_child_;
        break;
      case NodeStatus::SUCCESS:
      case NodeStatus::IDLE:  // executeTick() never returns IDLE
        ++current_child_;
        break;
    }
  }
  if (in_catch_) {
    if (children().back()->executeTick() == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    haltChildren();
    current_child_ = 0;
    in_catch_ = false;
    return NodeStatus::FAILURE;
  }
  const bool all_skipped = skipped_ == try_count;
  haltChildren();
  current_child_ = 0;
  skipped_ = 0;
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void TryCatchNode::halt() {
  const Expected<bool> catch_on_halt = getInput<bool>("catch_on_halt");
  if (catch_on_halt && *catch_on_halt && !in_catch_ && childrenCount() >= 2) {
    haltChildren(0);  // the catch child is IDLE here: only the try children are halted
    TreeNode* catch_child = children().back();
    if (catch_child->executeTick() == NodeStatus::RUNNING) catch_child->haltNode();
  }
  current_child_ = 0;
  skipped_ = 0;
  in_catch_ = false;
  ControlNode::halt();
}

}  // namespace sp::bt
