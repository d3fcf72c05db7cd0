#include "bt/controls/reactive_fallback.h"

namespace sp::bt {

NodeStatus ReactiveFallback::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);

  for (std::size_t index = 0; index < childrenCount(); ++index) {
    const NodeStatus child_status = children()[index]->executeTick();
    all_skipped = all_skipped && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        for (std::size_t other = 0; other < childrenCount(); ++other) {
          if (other != index) haltChild(other);
        }
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        haltChildren();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:  // executeTick() never returns IDLE
        break;
    }
  }
  haltChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

}  // namespace sp::bt
