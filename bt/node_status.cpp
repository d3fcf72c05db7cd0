#include "bt/node_status.h"

namespace sp::bt {

std::string_view toStr(NodeStatus status) {
  switch (status) {
    case NodeStatus::IDLE: return "IDLE";
    case NodeStatus::RUNNING: return "RUNNING";
    case NodeStatus::SUCCESS: return "SUCCESS";
    case NodeStatus::FAILURE: return "FAILURE";
    case NodeStatus::SKIPPED: return "SKIPPED";
  }
  return "UNKNOWN";
}

std::string_view toStr(NodeType type) {
  switch (type) {
    case NodeType::Undefined: return "Undefined";
    case NodeType::Action: return "Action";
    case NodeType::Condition: return "Condition";
    case NodeType::Control: return "Control";
    case NodeType::Decorator: return "Decorator";
    case NodeType::SubTree: return "SubTree";
  }
  return "Undefined";
}

}  // namespace sp::bt

namespace sp::bt {

template <> NodeStatus convertFromString<NodeStatus>(std::string_view text) {
  for (const NodeStatus status : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                                  NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    if (text == toStr(status)) return status;
  }
  throw RuntimeError("cannot convert \"" + std::string(text) +
                     "\" to NodeStatus (SUCCESS, FAILURE, SKIPPED, RUNNING or IDLE)");
}

}  // namespace sp::bt
