// AlwaysFailure (BT.CPP v4 built-in): a synchronous action that returns FAILURE at every tick.
#pragma once

#include "bt/action_node.h"

namespace sp::bt {

class AlwaysFailureNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};

}  // namespace sp::bt
