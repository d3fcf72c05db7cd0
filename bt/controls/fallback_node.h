// Fallback (BT.CPP v4 "Fallback", a.k.a. Selector): tries its children in order, OR semantics.
//
// Status contract:
//   - A child returning FAILURE or SKIPPED moves on to the next child in the same tick.
//   - RUNNING: returns RUNNING and resumes at that child on the next tick.
//   - SUCCESS: all children are reset, index 0, SUCCESS.
//   - All children failed: reset, index 0, FAILURE (SKIPPED when every child was SKIPPED).
//   - halt(): halts the running child, resets the index.
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class FallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  bool all_skipped_ = true;
};

}  // namespace sp::bt
