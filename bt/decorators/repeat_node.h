// Repeat (BT.CPP v4): runs a succeeding child num_cycles times.
//
// Port: num_cycles (int; -1 = forever).
// Status contract:
//   - Child SUCCESS: reset and run again in the same tick until num_cycles successes, then
//     SUCCESS. With num_cycles = -1 each cycle takes one tick (RUNNING in between), so a tick
//     always terminates. num_cycles = 0 returns SUCCESS without ticking the child.
//   - Child FAILURE: reset, counter cleared, FAILURE. RUNNING: RUNNING. SKIPPED: SKIPPED.
//   - halt(): halts the child, clears the counter.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<int>("num_cycles", "successful cycles before SUCCESS (-1: forever)")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    repeat_count_ = 0;
    DecoratorNode::halt();
  }

 private:
  int repeat_count_ = 0;
};

}  // namespace sp::bt
