// LoopInt / LoopDouble / LoopString / LoopBool (BT.CPP v4 LoopNode<T>): pops one value of a queue
// per iteration into `value` and runs the child on it.
//
// Ports: queue (inout: a literal "1;2;3", or a blackboard entry holding a SharedQueue<T>,
//        a std::vector<T> or such a string), if_empty (SUCCESS, FAILURE or SKIPPED; default
//        SUCCESS), value (out: the popped value).
// Status contract (as BT.CPP):
//   - When the child is not running, the next value is popped and written to `value`; with
//     nothing left, the tick returns if_empty.
//   - The child's FAILURE stops the loop: FAILURE. Otherwise (SUCCESS, SKIPPED, RUNNING) the
//     node answers RUNNING and pops the next value on the next tick: one iteration per tick.
//   - A literal queue starts over each time the node starts from IDLE. A queue entry holding a
//     SharedQueue<T> is consumed in place (other nodes see it shrink); a vector or text entry is
//     copied when the loop starts.
// A literal queue is checked at load time (every element must convert to T).
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "bt/decorator_node.h"

namespace sp::bt {

template <typename T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

/// "1;2;3" -> {1, 2, 3}; "" -> {}; a trailing ';' is ignored. Throws if an element does not
/// convert to T.
template <typename T>
SharedQueue<T> parseQueue(std::string_view text) {
  auto queue = std::make_shared<std::deque<T>>();
  if (text.empty()) return queue;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(';', start);
    const std::string_view part = text.substr(start, end == std::string_view::npos ? end : end - start);
    if (end == std::string_view::npos) {
      if (!part.empty() || queue->empty()) queue->push_back(convertFromString<T>(part));
      return queue;
    }
    queue->push_back(convertFromString<T>(part));
    start = end + 1;
  }
}


template <typename T>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {
    const Expected<std::string> raw = getRawPortValue("queue");
    if (raw && !blackboardPointer(*raw)) static_queue_ = parseQueue<T>(*raw);
  }

  static PortsList providedPorts() {
    auto queue = BidirectionalPort("queue", "values to loop over: \"a;b;c\" or {entry}");
    queue.second.check_literal = [](std::string_view text) -> std::string {
      try {
        static_cast<void>(parseQueue<T>(text));
        return {};
      } catch (const std::exception& e) {
        return e.what();
      }
    };
    return {queue,
            InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS,
                                  "status when the queue is empty: SUCCESS, FAILURE, SKIPPED"),
            OutputPort<T>("value", "the value of this iteration")};
  }

 protected:
  NodeStatus tick() override {
    if (status() == NodeStatus::IDLE) {
      child_running_ = false;
      current_.reset();
      if (static_queue_) current_ = std::make_shared<std::deque<T>>(*static_queue_);
    }
    bool popped = false;
    if (!child_running_) {
      if (!static_queue_) loadQueueFromBlackboard();
      if (current_ && !current_->empty()) {
        T value = current_->front();
        current_->pop_front();
        popped = true;
        const Result written = setOutput("value", value);
        if (!written) throw RuntimeError(written.error());
      }
    }
    if (!popped && !child_running_) return requireInput<NodeStatus>("if_empty");
    setStatus(NodeStatus::RUNNING);
    const NodeStatus child_status = child()->executeTick();
    child_running_ = child_status == NodeStatus::RUNNING;
    if (isStatusCompleted(child_status)) resetChild();
    return child_status == NodeStatus::FAILURE ? NodeStatus::FAILURE : NodeStatus::RUNNING;
  }
  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 private:
  void loadQueueFromBlackboard() {
    const Expected<std::string> raw = getRawPortValue("queue");
    if (!raw) throw RuntimeError(raw.error());
    const auto pointer = blackboardPointer(*raw);
    if (!pointer) return;
    const std::string key = resolveKey(*pointer, "queue");
    const std::shared_ptr<Blackboard::Entry> entry = blackboard()->getEntry(key);
    if (!entry || !entry->value.has_value()) {
      throw RuntimeError(fullPath() + ": port 'queue': blackboard entry '" + key + "' not found");
    }
    if (const auto* shared = std::any_cast<SharedQueue<T>>(&entry->value)) {
      current_ = *shared;
    } else if (current_) {
      return;  // a copied vector or text queue: keep consuming it
    } else if (const auto* vector = std::any_cast<std::vector<T>>(&entry->value)) {
      current_ = std::make_shared<std::deque<T>>(vector->begin(), vector->end());
    } else if (const auto* text = std::any_cast<std::string>(&entry->value)) {
      try {
        current_ = parseQueue<T>(*text);
      } catch (const std::exception& e) {
        throw RuntimeError(fullPath() + ": port 'queue': " + e.what());
      }
    } else {
      throw RuntimeError(fullPath() + ": port 'queue': entry '" + key + "' holds " +
                         entry->type_name + ", not a queue, vector or text of " + typeName<T>());
    }
  }

  SharedQueue<T> static_queue_;
  SharedQueue<T> current_;
  bool child_running_ = false;
};

}  // namespace sp::bt
