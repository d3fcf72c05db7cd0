#include "bt/controls/parallel_node.h"

#include <algorithm>

namespace sp::bt {

PortsList ParallelNode::providedPorts() {
  return {InputPort<int>("success_count", -1,
                         "number of children that must succeed (negative: from the end, -1 = all)"),
          InputPort<int>("failure_count", 1,
                         "number of children that must fail (negative: from the end, -1 = all)")};
}

int ParallelNode::threshold(int count, std::size_t children) {
  return count < 0 ? std::max(static_cast<int>(children) + count + 1, 0) : count;
}

int ParallelNode::readCount(const char* port) const {
  const Expected<int> value = getInput<int>(port);
  if (!value) throw RuntimeError(value.error());
  return *value;
}

void ParallelNode::clear() {
  completed_.clear();
  success_count_ = 0;
  failure_count_ = 0;
}

NodeStatus ParallelNode::tick() {
  const int success_port = readCount("success_count");
  const int failure_port = readCount("failure_count");
  const std::size_t children_count = childrenCount();
  const int n = static_cast<int>(children_count);
  const int success_required = threshold(success_port, children_count);
  const int failure_required = threshold(failure_port, children_count);
  if (success_required > n || failure_required > n) {
    throw RuntimeError(fullPath() + ": Parallel has " + std::to_string(n) +
                       " children, fewer than success_count " + std::to_string(success_required) +
                       " or failure_count " + std::to_string(failure_required));
  }
  setStatus(NodeStatus::RUNNING);

  int skipped = 0;
  for (std::size_t index = 0; index < children_count; ++index) {
    if (completed_.count(index) == 0) {
      switch (children()[index]->executeTick()) {
        case NodeStatus::SKIPPED:
          ++skipped;
          break;
        case NodeStatus::SUCCESS:
          completed_.insert(index);
          ++success_count_;
          break;
        case NodeStatus::FAILURE:
          completed_.insert(index);
          ++failure_count_;
          break;
        case NodeStatus::RUNNING:
        case NodeStatus::IDLE:  // executeTick() never returns IDLE
          break;
      }
    }
    const bool succeeded = success_count_ >= success_required ||
                           (success_port < 0 && success_count_ + skipped >= success_required);
    if (succeeded) {
      clear();
      haltChildren();
      return NodeStatus::SUCCESS;
    }
    const bool unreachable = n - failure_count_ < success_required;
    if (unreachable || failure_count_ >= failure_required) {
      clear();
      haltChildren();
      return NodeStatus::FAILURE;
    }
  }
  return skipped == n ? NodeStatus::SKIPPED : NodeStatus::RUNNING;
}

void ParallelNode::halt() {
  clear();
  ControlNode::halt();
}

}  // namespace sp::bt
