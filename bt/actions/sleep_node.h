// Sleep (BT.CPP v4 built-in): a stateful action that is RUNNING for msec milliseconds of the
// injected clock, then SUCCESS. It never blocks: the caller advances the clock between ticks.
//
// Port: msec (unsigned). msec = 0 succeeds on the first tick. halt() cancels the wait.
#pragma once

#include "bt/action_node.h"

namespace sp::bt {

class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;

  static PortsList providedPorts() {
    return {InputPort<unsigned>("msec", "milliseconds of the tree clock before SUCCESS")};
  }

  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

 private:
  double start_s_ = 0.0;
  double duration_s_ = 0.0;
};

}  // namespace sp::bt
