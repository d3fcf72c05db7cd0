#include "bt/controls/while_do_else_node.h"

namespace sp::bt {

NodeStatus WhileDoElseNode::tick() {
  const std::size_t children_count = childrenCount();
  if (children_count != 2 && children_count != 3) {
    throw LogicError(fullPath() + ": WhileDoElse needs 2 or 3 children");
  }
  setStatus(NodeStatus::RUNNING);

  const NodeStatus condition = children()[0]->executeTick();
  NodeStatus result = NodeStatus::FAILURE;
  switch (condition) {
    case NodeStatus::RUNNING:
      return NodeStatus::RUNNING;
    case NodeStatus::SUCCESS:
      if (children_count == 3) haltChild(2);
      result = children()[1]->executeTick();
      break;
    case NodeStatus::FAILURE:
      haltChild(1);
      if (children_count == 3) result = children()[2]->executeTick();
      break;
    case NodeStatus::SKIPPED:
    case NodeStatus::IDLE:
      result = NodeStatus::SKIPPED;
      break;
  }
  if (result == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  haltChildren();
  return result;
}

}  // namespace sp::bt
