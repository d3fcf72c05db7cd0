// SequenceWithMemory (BT.CPP v4): a Sequence that does not restart after a failure.
//
// Status contract:
//   - As Sequence for SUCCESS / SKIPPED / RUNNING children.
//   - FAILURE: the Sequence returns FAILURE but keeps its index: the next tick resumes at the
//     child that failed, not at the first child (children are reset to IDLE either way).
//   - All children done: reset, index 0, SUCCESS (SKIPPED when all were SKIPPED).
//   - halt(): halts the running child and keeps the index (BT.CPP v4 behaviour), so a halted
//     mission resumes where it stopped.
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class SequenceWithMemoryNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;

 private:
  std::size_t current_child_ = 0;
  bool all_skipped_ = true;
};

}  // namespace sp::bt
