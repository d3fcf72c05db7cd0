#include "bt/action_node.h"

namespace sp::bt {

NodeStatus StatefulActionNode::tick() {
  if (status() == NodeStatus::RUNNING) return onRunning();
  return onStart();
}

NodeStatus SimpleActionNode::tick() { return tick_functor_(*this); }

}  // namespace sp::bt
