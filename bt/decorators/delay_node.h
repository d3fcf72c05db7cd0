// Delay (BT.CPP v4): waits delay_msec on the injected clock before ticking its child.
//
// Port: delay_msec (unsigned). The wait starts at the first tick from IDLE.
// Status contract:
//   - Before the delay has elapsed: RUNNING, the child is not ticked.
//   - Afterwards the child is ticked and its status returned; when it completes, the child is
//     reset and the next tick starts a new delay. delay_msec = 0 ticks the child at once.
//   - halt(): halts the child and cancels the wait.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class DelayNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<unsigned>("delay_msec", "milliseconds to wait before ticking the child")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  bool started_ = false;
  double start_s_ = 0.0;
  double delay_s_ = 0.0;
};

}  // namespace sp::bt
