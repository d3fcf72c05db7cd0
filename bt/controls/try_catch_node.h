// TryCatch (BT.CPP v4 "TryCatch"): the children but the last are a try-block run as a Sequence;
// the last child is the catch-block.
//
// Port: catch_on_halt (bool, default false).
// Status contract:
//   - Try children run in order like a Sequence (SUCCESS/SKIPPED move on in the same tick,
//     RUNNING returns RUNNING and resumes there).
//   - All try children done: SUCCESS (SKIPPED when every try child was SKIPPED); children reset.
//   - A try child FAILS: the try-block is reset and the catch child runs (in the same tick, and
//     on the following ticks while it is RUNNING); when it completes, whatever its status,
//     TryCatch returns FAILURE.
//   - halt() during the try-block with catch_on_halt="true": the try children are halted and the
//     catch child is ticked once (halted if it answers RUNNING), then everything is reset.
// At least two children (checked at load time).
#pragma once

#include "bt/control_node.h"

namespace sp::bt {

class TryCatchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList providedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "if true, run the catch child when halted during the try-block")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  std::size_t skipped_ = 0;
  bool in_catch_ = false;
};

}  // namespace sp::bt
