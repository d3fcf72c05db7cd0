// IfThenElse (BT.CPP v4): 2 or 3 children: condition, then-branch, optional else-branch.
// Not reactive: the condition is evaluated once, then the chosen branch is ticked until it
// completes.
//
// Status contract:
//   - Condition RUNNING: RUNNING (condition ticked again next tick).
//   - Condition SUCCESS: tick child 2; FAILURE: tick child 3, or return FAILURE with 2 children;
//     SKIPPED: the node is SKIPPED.
//   - The branch's RUNNING is returned as is; its completion resets all children and is returned.
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class IfThenElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t branch_ = 0;  ///< 0: condition not decided yet
};

}  // namespace sp::bt
