#include "bt/decorators/retry_node.h"

namespace sp::bt {

NodeStatus RetryNode::tick() {
  const int max_attempts = requireInput<int>("num_attempts");
  setStatus(NodeStatus::RUNNING);

  bool do_loop = try_count_ < max_attempts || max_attempts == -1;
  while (do_loop) {
    switch (child()->executeTick()) {
      case NodeStatus::SUCCESS:
        try_count_ = 0;
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        ++try_count_;
        resetChild();
        if (max_attempts == -1) return NodeStatus::RUNNING;  // next attempt on the next tick
        do_loop = try_count_ < max_attempts;
        break;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::RUNNING:
      case NodeStatus::IDLE:
        return NodeStatus::RUNNING;
    }
  }
  try_count_ = 0;
  return NodeStatus::FAILURE;
}

}  // namespace sp::bt
