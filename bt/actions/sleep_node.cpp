#include "bt/actions/sleep_node.h"

#include "bt/timing.h"

namespace sp::bt {

NodeStatus SleepNode::onStart() {
  duration_s_ = static_cast<double>(requireInput<unsigned>("msec")) * 1e-3;
  if (duration_s_ <= 0.0) return NodeStatus::SUCCESS;
  start_s_ = clock().now_s();
  return NodeStatus::RUNNING;
}

NodeStatus SleepNode::onRunning() {
  return hasElapsed(start_s_, clock().now_s(), duration_s_) ? NodeStatus::SUCCESS
                                                            : NodeStatus::RUNNING;
}

}  // namespace sp::bt
