// Sequence (BT.CPP v4 "Sequence"): ticks its children in order, AND semantics.
//
// Status contract:
//   - A child returning SUCCESS or SKIPPED moves on to the next child in the same tick.
//   - RUNNING: the Sequence returns RUNNING and resumes at that child on the next tick (children
//     before it are not ticked again; use ReactiveSequence for conditions checked every tick).
//   - FAILURE: all children are reset, the index goes back to 0, the Sequence returns FAILURE.
//   - All children done: reset, index 0, SUCCESS (SKIPPED when every child was SKIPPED).
//   - halt(): halts the running child, resets the index.
// AsyncSequence (async = true): the same, but after a child that went from IDLE to SUCCESS in
// one tick it returns RUNNING and continues with the next child on the next tick (BT.CPP yields
// there to let other branches run).
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class SequenceNode : public ControlNode {
 public:
  SequenceNode(const std::string& name, const NodeConfig& config, bool async = false)
      : ControlNode(name, config), async_(async) {}

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  bool all_skipped_ = true;
  bool async_ = false;
};

}  // namespace sp::bt
