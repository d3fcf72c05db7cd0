// Parallel (BT.CPP v4 "Parallel"): ticks all children every tick (one thread, in order).
//
// Ports: success_count (int, default -1), failure_count (int, default 1). A negative count T
// means "children + T + 1": -1 is all children, -2 all but one. Thresholds above the number of
// children are a RuntimeError at tick time (the tree could never finish).
//
// Status contract:
//   - A child that returned SUCCESS or FAILURE is not ticked again until the Parallel completes.
//   - SUCCESS as soon as successes >= success threshold (with a negative success_count, SKIPPED
//     children count as successes).
//   - FAILURE as soon as failures >= failure threshold, or when too few children remain for the
//     success threshold to be reachable.
//   - Completing resets (halts) every child; SKIPPED when all children were SKIPPED, else RUNNING.
#pragma once

#include <set>

#include "bt/control_node.h"

namespace sp::bt {

class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList providedPorts();

  /// Threshold for `count` with `children` children (negative counts from the end).
  static int threshold(int count, std::size_t children);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int readCount(const char* port) const;
  void clear();

  std::set<std::size_t> completed_;
  int success_count_ = 0;
  int failure_count_ = 0;
};

}  // namespace sp::bt
