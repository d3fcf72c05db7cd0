// UnsetBlackboard (BT.CPP v4 built-in): removes the blackboard entry named by `key`.
//
// Port: key (string, the entry's name). Returns SUCCESS, also when there was no such entry.
#pragma once

#include "bt/action_node.h"

namespace sp::bt {

class UnsetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

  static PortsList providedPorts() {
    return {InputPort<std::string>("key", "name of the entry to remove")};
  }

 protected:
  NodeStatus tick() override {
    static_cast<void>(blackboard()->unset(requireInput<std::string>("key")));
    return NodeStatus::SUCCESS;
  }
};

}  // namespace sp::bt
