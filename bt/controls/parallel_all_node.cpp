#include "bt/controls/parallel_all_node.h"

#include "bt/controls/parallel_node.h"

namespace sp::bt {

NodeStatus ParallelAllNode::tick() {
  const int max_failures = requireInput<int>("max_failures");
  const std::size_t n = childrenCount();
  const int threshold = ParallelNode::threshold(max_failures, n);
  if (threshold > static_cast<int>(n)) {
    throw RuntimeError(fullPath() + ": ParallelAll has " + std::to_string(n) +
                       " children, fewer than max_failures " + std::to_string(threshold));
  }
  setStatus(NodeStatus::RUNNING);
  std::size_t skipped = 0;
  for (std::size_t index = 0; index < n; ++index) {
    if (completed_.count(index) > 0) continue;
    switch (children()[index]->executeTick()) {
      case NodeStatus::SUCCESS:
        completed_.insert(index);
        break;
      case NodeStatus::FAILURE:
        completed_.insert(index);
        ++failures_;
        break;
      case NodeStatus::SKIPPED:
        ++skipped;
        break;
      case NodeStatus::RUNNING:
      case NodeStatus::IDLE:
        break;
    }
  }
  if (skipped == n) return NodeStatus::SKIPPED;
  if (skipped + completed_.size() < n) return NodeStatus::RUNNING;
  const bool failed = failures_ >= static_cast<std::size_t>(threshold);
  haltChildren();
  completed_.clear();
  failures_ = 0;
  return failed ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
}

void ParallelAllNode::halt() {
  completed_.clear();
  failures_ = 0;
  ControlNode::halt();
}

}  // namespace sp::bt
