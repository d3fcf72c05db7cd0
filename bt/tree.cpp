#include "bt/tree.h"

#include <cstdio>
#include <exception>
#include <utility>

namespace sp::bt {

Tree::Tree() : context_(std::make_unique<TreeContext>()) {}
Tree::Tree(Tree&& other) noexcept
    : context_(std::move(other.context_)),
      nodes_(std::move(other.nodes_)),
      subtrees_(std::move(other.subtrees_)),
      root_(std::exchange(other.root_, nullptr)) {}

Tree& Tree::operator=(Tree&& other) noexcept {
  if (this != &other) {
    halt_noexcept();
    context_ = std::move(other.context_);
    nodes_ = std::move(other.nodes_);
    subtrees_ = std::move(other.subtrees_);
    root_ = std::exchange(other.root_, nullptr);
  }
  return *this;
}

Tree::~Tree() {
  // Give RUNNING stateful actions their onHalted() (BT.CPP does the same on destruction).
  halt_noexcept();
}

void Tree::halt_noexcept() noexcept {
  if (root_ == nullptr) return;
  try {
    root_->haltNode();
  } catch (const std::exception& e) {
    // A destructor must not throw (fuzz_tree_xml: an _onHalted script naming a missing entry
    // ended the program); the error is not lost.
    std::fprintf(stderr, "bt: halting the tree on destruction: %s\n", e.what());
  }
}

NodeStatus Tree::tickOnce() {
  if (root_ == nullptr) throw LogicError("Tree::tickOnce() on an empty tree");
  context_->tree_tick_start = context_->tick_seq;
  const NodeStatus status = root_->executeTick();
  if (isStatusCompleted(status)) root_->haltNode();  // not RUNNING: only resets it to IDLE
  return status;
}

NodeStatus Tree::tickWhileRunning(std::size_t max_ticks,
                                  const std::function<void()>& between_ticks) {
  NodeStatus status = NodeStatus::RUNNING;
  for (std::size_t tick = 0; tick < max_ticks; ++tick) {
    if (tick > 0 && between_ticks) between_ticks();
    status = tickOnce();
    if (status != NodeStatus::RUNNING) return status;
  }
  return status;
}

void Tree::haltTree() {
  if (root_ != nullptr) root_->haltNode();
}

Blackboard::Ptr Tree::rootBlackboard() const {
  return subtrees_.empty() ? nullptr : subtrees_.front().blackboard;
}

std::vector<TreeNode*> Tree::findNodes(const std::string& name) const {
  std::vector<TreeNode*> found;
  for (const auto& node : nodes_) {
    if (node->name() == name) found.push_back(node.get());
  }
  return found;
}

}  // namespace sp::bt
