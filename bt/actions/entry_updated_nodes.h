// Nodes that react to blackboard writes (BT.CPP v4): each entry counts its writes
// (Blackboard::Entry::sequence_id) and each node remembers the count it saw last.
//
//   WasEntryUpdated    (action)    SUCCESS if `entry` was written since this node's previous
//                                  tick (the first tick after any write counts), else FAILURE;
//                                  FAILURE when the entry does not exist.
//   SkipUnlessUpdated  (decorator) ticks its child only if `entry` was updated, else SKIPPED;
//   WaitValueUpdate    (decorator) same, but RUNNING (waits) instead of SKIPPED.
//   Both decorators keep ticking a RUNNING child without checking the entry again.
// Port: entry ("{key}" or the key's name).
#pragma once

#include <cstdint>

#include "bt/action_node.h"
#include "bt/decorator_node.h"

namespace sp::bt {

namespace detail {
/// The key named by the node's `entry` port ("{key}" or "key"); LogicError when missing.
std::string entryKey(const TreeNode& node);
}  // namespace detail

class EntryUpdatedAction : public SyncActionNode {
 public:
  EntryUpdatedAction(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config), key_(detail::entryKey(*this)) {}

  static PortsList providedPorts() { return {InputPort("entry", "entry to check")}; }

 protected:
  NodeStatus tick() override {
    const std::shared_ptr<Blackboard::Entry> entry = blackboard()->getEntry(key_);
    if (!entry) return NodeStatus::FAILURE;
    const std::uint64_t previous = seen_;
    seen_ = entry->sequence_id;
    return previous != seen_ ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  std::string key_;
  std::uint64_t seen_ = 0;
};

class EntryUpdatedDecorator : public DecoratorNode {
 public:
  EntryUpdatedDecorator(const std::string& name, const NodeConfig& config,
                        NodeStatus if_not_updated)
      : DecoratorNode(name, config), key_(detail::entryKey(*this)), if_not_updated_(if_not_updated) {}

  static PortsList providedPorts() { return {InputPort("entry", "entry to check")}; }

 protected:
  NodeStatus tick() override {
    if (!child_running_) {
      const std::shared_ptr<Blackboard::Entry> entry = blackboard()->getEntry(key_);
      if (!entry) return if_not_updated_;
      const std::uint64_t previous = seen_;
      seen_ = entry->sequence_id;
      if (previous == seen_) return if_not_updated_;
    }
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    child_running_ = child_status == NodeStatus::RUNNING;
    if (isStatusCompleted(child_status)) resetChild();
    return child_status;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  std::string key_;
  NodeStatus if_not_updated_;
  std::uint64_t seen_ = 0;
  bool child_running_ = false;
};

}  // namespace sp::bt
