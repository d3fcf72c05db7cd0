// ControlNode: base of nodes with one or more children (Sequence, Fallback, Parallel, ...).
//
// Status contract: a control node resets (haltChild) every child it has ticked before it returns
// a completed status, so after SUCCESS/FAILURE/SKIPPED its whole subtree is IDLE. halt() halts
// the RUNNING children and resets the rest (haltNode semantics). Children are owned by the Tree.
#pragma once

#include <vector>

#include "bt/tree_node.h"

namespace sp::bt {

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;

  [[nodiscard]] NodeType type() const final { return NodeType::Control; }
  void addChild(TreeNode* child) { children_.push_back(child); }
  [[nodiscard]] const std::vector<TreeNode*>& children() const { return children_; }
  [[nodiscard]] std::size_t childrenCount() const final { return children_.size(); }
  [[nodiscard]] const TreeNode* childAt(std::size_t index) const final {
    return index < children_.size() ? children_[index] : nullptr;
  }

 protected:
  void halt() override { haltChildren(); }
  void haltChild(std::size_t index) { children_.at(index)->haltNode(); }
  /// haltNode() on children [first, end): RUNNING ones are halted, the others reset to IDLE.
  void haltChildren(std::size_t first = 0) {
    for (std::size_t i = first; i < children_.size(); ++i) children_[i]->haltNode();
  }

 private:
  std::vector<TreeNode*> children_;
};

}  // namespace sp::bt
