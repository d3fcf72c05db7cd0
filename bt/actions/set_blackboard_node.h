// SetBlackboard (BT.CPP v4 built-in): writes `value` into the blackboard entry `output_key`.
//
// Ports: value (any: a literal stored as text, or "{other}" to copy that entry with its type),
//        output_key (the entry name, written "name" or "{name}").
// Returns SUCCESS; FAILURE when the write is refused (missing source entry, type clash).
#pragma once

#include "bt/action_node.h"

namespace sp::bt {

class SetBlackboardNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

  static PortsList providedPorts() {
    return {InputPort("value", "value to write: a literal or {entry} to copy"),
            BidirectionalPort("output_key", "name of the blackboard entry written")};
  }

  /// Why the last tick returned FAILURE ("" after SUCCESS).
  [[nodiscard]] const std::string& lastError() const { return last_error_; }

 protected:
  NodeStatus tick() override;

 private:
  std::string last_error_;
};

}  // namespace sp::bt
