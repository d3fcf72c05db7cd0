// RetryUntilSuccessful (BT.CPP v4): re-runs a failing child up to num_attempts times.
//
// Port: num_attempts (int; -1 = forever).
// Status contract:
//   - Child SUCCESS: reset, counter cleared, SUCCESS.
//   - Child FAILURE: reset and tried again in the same tick while attempts remain; FAILURE after
//     the last attempt. With num_attempts = -1 each further attempt happens on the next tick
//     (the node answers RUNNING in between), so a tick always terminates: BT.CPP would loop
//     inside one tick forever on a synchronous child that always fails.
//   - Child RUNNING: RUNNING. Child SKIPPED: SKIPPED.
//   - halt(): halts the child, clears the counter.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class RetryNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<int>("num_attempts",
                           "attempts before giving up with FAILURE (-1: retry forever)")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    try_count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int try_count_ = 0;
};

}  // namespace sp::bt
