#include "bt/introspection.h"

#include <sstream>

#include "bt/subtree_node.h"

namespace sp::bt {

namespace {

NodeInfo infoOf(const TreeNode& node, int depth) {
  return NodeInfo{&node,          node.name(),    node.registrationName(), node.type(),
                  node.status(),  node.lastTickStatus(), depth,            node.fullPath()};
}

void visit(const TreeNode& node, int depth, const std::function<void(const NodeInfo&)>& visitor) {
  visitor(infoOf(node, depth));
  for (std::size_t i = 0; i < node.childrenCount(); ++i) {
    if (const TreeNode* child = node.childAt(i)) visit(*child, depth + 1, visitor);
  }
}

std::string portsText(const TreeNode& node) {
  std::string out;
  const auto append = [&out](const std::string& item) { out += (out.empty() ? "" : " ") + item; };
  if (node.type() == NodeType::SubTree) {
    for (const auto& [attribute, value] : node.config().input_ports) append(attribute + "=" + value);
    return out;
  }
  for (const auto& [name, port] : node.config().ports) {
    const auto& given =
        port.direction == PortDirection::OUTPUT ? node.config().output_ports : node.config().input_ports;
    const auto it = given.find(name);
    const std::string direction = port.direction == PortDirection::INPUT    ? ""
                                  : port.direction == PortDirection::OUTPUT ? "out:"
                                                                            : "inout:";
    if (it != given.end()) {
      append(direction + name + "=" + it->second);
    } else if (port.default_value) {
      append(direction + name + "=" + *port.default_value + " (default)");
    } else {
      append(direction + name + " (unset)");
    }
  }
  return out;
}

}  // namespace

void visitNodes(const Tree& tree, const std::function<void(const NodeInfo&)>& visitor) {
  if (tree.rootNode() != nullptr) visit(*tree.rootNode(), 0, visitor);
}

std::vector<NodeInfo> activeBranch(const Tree& tree) {
  std::vector<NodeInfo> branch;
  const TreeNode* node = tree.rootNode();
  const std::uint64_t tick_start = tree.lastTickStart();
  int depth = 0;
  while (node != nullptr && node->lastTickSeq() > tick_start) {
    branch.push_back(infoOf(*node, depth++));
    const TreeNode* next = nullptr;
    for (std::size_t i = 0; i < node->childrenCount(); ++i) {
      const TreeNode* child = node->childAt(i);
      if (child == nullptr || child->lastTickSeq() <= tick_start) continue;
      if (child->status() == NodeStatus::RUNNING) {
        next = child;
        break;
      }
      if (next == nullptr || child->lastTickSeq() > next->lastTickSeq()) next = child;
    }
    node = next;
  }
  return branch;
}

std::string formatBranch(const std::vector<NodeInfo>& branch) {
  std::string out;
  for (const NodeInfo& info : branch) out += (out.empty() ? "" : " > ") + info.name;
  if (!branch.empty()) out += " [" + std::string(toStr(branch.back().last_tick_status)) + "]";
  return out;
}

std::string describe(const Tree& tree) {
  std::ostringstream out;
  if (!tree.subtrees().empty()) out << "BehaviorTree " << tree.subtrees().front().tree_id << "\n";
  visitNodes(tree, [&out](const NodeInfo& info) {
    out << std::string(static_cast<std::size_t>(2 * (info.depth + 1)), ' ') << info.id;
    if (info.type == NodeType::SubTree) {
      out << " -> " << static_cast<const SubTreeNode*>(info.node)->subtreeID();
    }
    if (info.name != info.id) out << " \"" << info.name << "\"";
    out << " (" << toStr(info.type) << ", line " << info.node->config().xml_line << ")";
    const std::string ports = portsText(*info.node);
    if (!ports.empty()) out << "  " << ports;
    out << "\n";
  });
  return out.str();
}

}  // namespace sp::bt
