// ReactiveSequence (BT.CPP v4): ticks every child from the first one at every tick, so the
// conditions in front of a running action are re-checked each tick.
//
// Status contract:
//   - SUCCESS / SKIPPED child: go on to the next child in the same tick.
//   - RUNNING child: every other child is halted/reset (a previously running action further
//     right is halted), the node returns RUNNING.
//   - FAILURE child: all children are halted (the running action is interrupted), FAILURE.
//   - All children done: reset, SUCCESS (SKIPPED when all were SKIPPED).
//   BT.CPP throws when two different children return RUNNING in turn; this core halts the
//   earlier one instead, which is what that exception protects.
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class ReactiveSequence : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace sp::bt
