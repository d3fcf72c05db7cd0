// NodeStatus and NodeType with BehaviorTree.CPP v4 meanings.
//
// Status contract (every node in this library honours it):
//   IDLE     the node is not running: never ticked, completed and reset by its parent, or halted.
//            A tick never returns IDLE.
//   RUNNING  the node needs more ticks to finish; only RUNNING nodes receive halt().
//   SUCCESS / FAILURE  the node finished in this tick.
//   SKIPPED  the node chose not to run (RunOnce with then_skip); parents treat it as "absent".
#pragma once

#include <string_view>

#include "bt/string_conversion.h"

namespace sp::bt {

enum class NodeStatus { IDLE, RUNNING, SUCCESS, FAILURE, SKIPPED };

enum class NodeType { Undefined, Action, Condition, Control, Decorator, SubTree };

/// "IDLE", "RUNNING", ... (the spelling BT.CPP and Groot2 use).
std::string_view toStr(NodeStatus status);
/// "Action", "Condition", "Control", "Decorator", "SubTree" (the XML tag names).
std::string_view toStr(NodeType type);

/// "SUCCESS", "FAILURE", "SKIPPED", "RUNNING", "IDLE" (port literals such as if_empty, else).
template <> NodeStatus convertFromString<NodeStatus>(std::string_view text);

/// SUCCESS, FAILURE or SKIPPED: the node finished this tick.
inline bool isStatusCompleted(NodeStatus status) {
  return status == NodeStatus::SUCCESS || status == NodeStatus::FAILURE ||
         status == NodeStatus::SKIPPED;
}

}  // namespace sp::bt
