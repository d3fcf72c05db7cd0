// SubTree (BT.CPP v4 `<SubTree ID="X"/>`): runs the root of another BehaviorTree with its own
// blackboard, whose parent is the blackboard of the tree that contains the SubTree node.
//
// Port remapping (done by the factory when the tree is built):
//   attr="{key}"     the subtree's entry `attr` is the parent's entry `key` (shared, both ways)
//   attr="{=}"       the subtree's entry `attr` is the parent's entry `attr`
//   attr="literal"   the subtree's entry `attr` starts as the text "literal"
//   _autoremap="true"  every subtree key not starting with '_' is the parent's entry of that name
// Status contract: the child's status is returned; a completed child is reset; halt() halts it.
#pragma once

#include "bt/decorator_node.h"

namespace sp::bt {

class SubTreeNode : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, const NodeConfig& config, std::string subtree_id)
      : DecoratorNode(name, config), subtree_id_(std::move(subtree_id)) {}

  [[nodiscard]] NodeType type() const final { return NodeType::SubTree; }
  /// The ID of the BehaviorTree this node runs.
  [[nodiscard]] const std::string& subtreeID() const { return subtree_id_; }

 protected:
  NodeStatus tick() override {
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    if (isStatusCompleted(child_status)) resetChild();
    return child_status;
  }

 private:
  std::string subtree_id_;
};

}  // namespace sp::bt
