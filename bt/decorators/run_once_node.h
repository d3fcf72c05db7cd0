// RunOnce (BT.CPP v4): ticks its child until it completes once, never again.
//
// Port: then_skip (bool, default true).
// Status contract:
//   - Until the child has completed: the child's status (RUNNING included).
//   - Afterwards: SKIPPED when then_skip is true, else the status the child completed with.
//   - halt() before completion halts the child; the next tick starts it again.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class RunOnceNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<bool>("then_skip", true,
                            "after the first completion: SKIPPED if true, else that status")};
  }

 protected:
  NodeStatus tick() override {
    const bool then_skip = requireInput<bool>("then_skip");
    if (already_ticked_) return then_skip ? NodeStatus::SKIPPED : returned_status_;
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    if (isStatusCompleted(child_status)) {
      already_ticked_ = true;
      returned_status_ = child_status;
      resetChild();
    }
    return child_status;
  }

 private:
  bool already_ticked_ = false;
  NodeStatus returned_status_ = NodeStatus::IDLE;
};

}  // namespace sp::bt
