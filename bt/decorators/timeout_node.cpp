#include "bt/decorators/timeout_node.h"

#include "bt/timing.h"

namespace sp::bt {

NodeStatus TimeoutNode::tick() {
  if (!started_) {
    timeout_s_ = static_cast<double>(requireInput<unsigned>("msec")) * 1e-3;
    start_s_ = clock().now_s();
    started_ = true;
  }
  setStatus(NodeStatus::RUNNING);

  if (timeout_s_ > 0.0 && hasElapsed(start_s_, clock().now_s(), timeout_s_)) {
    resetChild();
    started_ = false;
    return NodeStatus::FAILURE;
  }
  const NodeStatus child_status = child()->executeTick();
  if (isStatusCompleted(child_status)) {
    resetChild();
    started_ = false;
  }
  return child_status;
}

}  // namespace sp::bt
