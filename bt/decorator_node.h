// DecoratorNode: base of nodes with exactly one child (Inverter, Retry, Timeout, ...).
//
// Status contract: a decorator resets its child before returning a completed status; halt()
// halts the child if it is RUNNING (haltNode semantics).
#pragma once

#include "bt/tree_node.h"

namespace sp::bt {

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;

  [[nodiscard]] NodeType type() const override { return NodeType::Decorator; }
  void setChild(TreeNode* child) { child_ = child; }
  [[nodiscard]] TreeNode* child() const { return child_; }
  [[nodiscard]] std::size_t childrenCount() const final { return child_ != nullptr ? 1 : 0; }
  [[nodiscard]] const TreeNode* childAt(std::size_t index) const final {
    return index == 0 ? child_ : nullptr;
  }

 protected:
  void halt() override { resetChild(); }
  /// haltNode() on the child: halted if RUNNING, reset to IDLE otherwise.
  void resetChild() {
    if (child_ != nullptr) child_->haltNode();
  }

 private:
  TreeNode* child_ = nullptr;
};

}  // namespace sp::bt
