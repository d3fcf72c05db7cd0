// Tree: an instantiated behavior tree, the owner of its nodes and blackboards (BT.CPP v4 Tree).
//
// Contract:
//   - tickOnce() ticks the root once and returns its status (never IDLE). A root that
//     completes is reset to IDLE, so the next tickOnce() starts the tree again.
//   - tickWhileRunning() ticks until the root completes or max_ticks ticks were done (RUNNING is
//     returned then). It never sleeps: between_ticks (e.g. advancing a SimClock) runs between
//     consecutive ticks.
//   - haltTree() halts the running nodes; afterwards every node is IDLE. A halt script
//     (_onHalted) that fails throws out of haltTree(); destruction and move-assignment halt
//     too but never throw: the error is written to stderr and the nodes are destroyed.
//   - Time comes from the clock given to the factory; the Tree holds no threads.
// Exceptions from nodes (RuntimeError, LogicError) propagate out of tickOnce().
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bt/tree_node.h"

namespace sp::bt {

class Tree {
 public:
  /// One BehaviorTree instance inside the Tree (the main tree is the first).
  struct Subtree {
    Blackboard::Ptr blackboard;
    std::string tree_id;
    std::string instance_path;  ///< "MainTree", "MainTree/approach_goal", ...
  };

  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  NodeStatus tickOnce();
  NodeStatus tickWhileRunning(std::size_t max_ticks,
                              const std::function<void()>& between_ticks = {});
  void haltTree();

  [[nodiscard]] TreeNode* rootNode() const { return root_; }
  [[nodiscard]] Blackboard::Ptr rootBlackboard() const;
  [[nodiscard]] const std::vector<Subtree>& subtrees() const { return subtrees_; }
  /// Every node, parents before children (depth-first pre-order).
  [[nodiscard]] const std::vector<std::unique_ptr<TreeNode>>& nodes() const { return nodes_; }
  /// Number of TreeNode::executeTick() calls so far (identifies "this tick" for introspection).
  [[nodiscard]] std::uint64_t tickSequence() const { return context_->tick_seq; }
  /// tickSequence() when the latest tickOnce() started.
  [[nodiscard]] std::uint64_t lastTickStart() const { return context_->tree_tick_start; }

  /// Nodes whose name is `name`, in pre-order.
  [[nodiscard]] std::vector<TreeNode*> findNodes(const std::string& name) const;

 private:
  friend class TreeBuilder;
  void halt_noexcept() noexcept;

  std::unique_ptr<TreeContext> context_;
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  std::vector<Subtree> subtrees_;
  TreeNode* root_ = nullptr;
};

}  // namespace sp::bt
