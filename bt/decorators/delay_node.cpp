#include "bt/decorators/delay_node.h"

#include "bt/timing.h"

namespace sp::bt {

NodeStatus DelayNode::tick() {
  if (!started_) {
    delay_s_ = static_cast<double>(requireInput<unsigned>("delay_msec")) * 1e-3;
    start_s_ = clock().now_s();
    started_ = true;
  }
  setStatus(NodeStatus::RUNNING);

  if (!hasElapsed(start_s_, clock().now_s(), delay_s_)) return NodeStatus::RUNNING;
  const NodeStatus child_status = child()->executeTick();
  if (isStatusCompleted(child_status)) {
    resetChild();
    started_ = false;
  }
  return child_status;
}

}  // namespace sp::bt
