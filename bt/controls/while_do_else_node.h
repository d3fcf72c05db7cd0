// WhileDoElse (BT.CPP v4): 2 or 3 children: condition, do-branch, optional else-branch.
// Reactive: the condition is ticked at every tick, and a change of its answer halts the branch
// that was running.
//
// Status contract:
//   - Condition RUNNING: RUNNING. SKIPPED: everything reset, SKIPPED.
//   - Condition SUCCESS: halt the else-branch, tick the do-branch.
//   - Condition FAILURE: halt the do-branch, tick the else-branch (FAILURE with 2 children).
//   - The branch's RUNNING is returned; its completion resets all children and is returned.
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class WhileDoElseNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace sp::bt
