// AlwaysSuccess (BT.CPP v4 built-in): a synchronous action that returns SUCCESS at every tick.
#pragma once

#include "bt/action_node.h"

namespace sp::bt {

class AlwaysSuccessNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

}  // namespace sp::bt
