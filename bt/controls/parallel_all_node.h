// ParallelAll (BT.CPP v4 "ParallelAll"): ticks every child until all of them have completed,
// then answers FAILURE if at least max_failures failed, else SUCCESS.
//
// Port: max_failures (int, default 1; negative counts from the end: -1 = all children).
// Status contract:
//   - A completed child is not ticked again until ParallelAll completes; SKIPPED children count
//     as done. All children SKIPPED in one tick: SKIPPED.
//   - RUNNING while a child is still RUNNING; completing resets every child.
//   - A threshold above the number of children is a RuntimeError (the node could never fail).
#pragma once

#include <set>

#include "bt/control_node.h"

namespace sp::bt {

class ParallelAllNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList providedPorts() {
    return {InputPort<int>("max_failures", 1,
                           "FAILURE when at least this many children failed "
                           "(negative: from the end, -1 = all)")};
  }

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::set<std::size_t> completed_;
  std::size_t failures_ = 0;
};

}  // namespace sp::bt
