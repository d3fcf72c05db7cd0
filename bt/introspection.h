// Introspection of a live Tree, for the demo HUD, logs and `speedpilot tree check`.
//
//   visitNodes(tree, fn)  every node depth-first from the root (SubTree contents included), with
//                         its name, ID, type, status and depth (root = 0).
//   activeBranch(tree)    the path the latest tick took: from the root, the RUNNING child if
//                         there is one, else the child ticked last, down to a leaf. Empty before
//                         the first tick.
//   formatBranch(branch)  "MainTree > Drive > FollowLane [RUNNING]" (one HUD line).
//   describe(tree)        an indented dump, one node per line with its type, XML line and every
//                         declared port (value from the XML, or its default).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bt/tree.h"

namespace sp::bt {

struct NodeInfo {
  const TreeNode* node = nullptr;
  std::string name;
  std::string id;  ///< registration ID ("Sequence", "SubTree", custom IDs)
  NodeType type = NodeType::Undefined;
  NodeStatus status = NodeStatus::IDLE;
  NodeStatus last_tick_status = NodeStatus::IDLE;
  int depth = 0;
  std::string path;
};

void visitNodes(const Tree& tree, const std::function<void(const NodeInfo&)>& visitor);

std::vector<NodeInfo> activeBranch(const Tree& tree);

std::string formatBranch(const std::vector<NodeInfo>& branch);

std::string describe(const Tree& tree);

}  // namespace sp::bt
