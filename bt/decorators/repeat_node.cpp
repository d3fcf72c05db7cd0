#include "bt/decorators/repeat_node.h"

namespace sp::bt {

NodeStatus RepeatNode::tick() {
  const int num_cycles = requireInput<int>("num_cycles");
  setStatus(NodeStatus::RUNNING);

  bool do_loop = repeat_count_ < num_cycles || num_cycles == -1;
  while (do_loop) {
    switch (child()->executeTick()) {
      case NodeStatus::SUCCESS:
        ++repeat_count_;
        resetChild();
        if (num_cycles == -1) return NodeStatus::RUNNING;  // next cycle on the next tick
        do_loop = repeat_count_ < num_cycles;
        break;
      case NodeStatus::FAILURE:
        repeat_count_ = 0;
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::SKIPPED:
        resetChild();
        return NodeStatus::SKIPPED;
      case NodeStatus::RUNNING:
      case NodeStatus::IDLE:
        return NodeStatus::RUNNING;
    }
  }
  repeat_count_ = 0;
  return NodeStatus::SUCCESS;
}

}  // namespace sp::bt
