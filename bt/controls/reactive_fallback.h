// ReactiveFallback (BT.CPP v4): ticks every child from the first one at every tick, so a
// higher-priority child that starts succeeding pre-empts a running lower-priority one.
//
// Status contract:
//   - FAILURE / SKIPPED child: go on to the next child in the same tick.
//   - RUNNING child: every other child is halted/reset, the node returns RUNNING.
//   - SUCCESS child: all children are halted (a running lower-priority action is interrupted),
//     SUCCESS.
//   - All children failed: reset, FAILURE (SKIPPED when all were SKIPPED).
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class ReactiveFallback : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace sp::bt
