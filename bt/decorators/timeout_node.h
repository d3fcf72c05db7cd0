// Timeout (BT.CPP v4): halts a child that runs for too long, on the injected clock.
//
// Port: msec (unsigned; 0 = no timeout). The deadline starts at the first tick from IDLE.
// Status contract:
//   - A tick at clock time >= start + msec halts the child and returns FAILURE without ticking it.
//   - Otherwise the child is ticked: RUNNING is returned; a completed status resets the child
//     and is returned.
//   - halt(): halts the child; the next tick starts a new deadline.
// BT.CPP fires a timer thread; here the check happens at the tick, so the caller's tick period
// bounds the lateness (deterministic, no threads).
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

  static PortsList providedPorts() {
    return {InputPort<unsigned>("msec", "after this many milliseconds the child is halted and "
                                        "the node returns FAILURE")};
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
  double timeout_s_ = 0.0;
};

}  // namespace sp::bt
