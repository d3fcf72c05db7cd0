// SwitchN (BT.CPP v4 "Switch2" ... "Switch6"): runs the child whose case_i equals `variable`,
// or the last child (default) when none does.
//
// Ports: variable (string), case_1 ... case_N (string). Equality is textual, or numeric when both
// sides read as numbers ("1" == "1.0"), or through the scripting enums (variable "RED" matches
// case "0" when the enum RED = 0 is registered). A missing `variable` selects the default.
// Status contract: the selected child's status; a previously RUNNING child that is no longer
// selected is halted first; a completed child resets the node. Exactly N + 1 children (load).
#pragma once

#include <string>
#include <vector>

#include "bt/control_node.h"
#include "bt/script.h"

namespace sp::bt {

namespace detail {
/// Switch's case comparison (see above).
bool switchCaseMatches(const std::string& variable, const std::string& value,
                       const ScriptingEnums* enums);
}  // namespace detail

template <std::size_t N>
class SwitchNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

  static PortsList providedPorts() {
    PortsList ports;
    ports.insert(InputPort<std::string>("variable", "value compared with the cases"));
    for (std::size_t i = 1; i <= N; ++i) {
      ports.insert(InputPort<std::string>("case_" + std::to_string(i),
                                          "child " + std::to_string(i) + " runs on a match"));
    }
    return ports;
  }

 protected:
  NodeStatus tick() override {
    std::size_t match = N;  // the default child
    if (const Expected<std::string> variable = getInput<std::string>("variable")) {
      for (std::size_t i = 0; i < N; ++i) {
        const Expected<std::string> value = getInput<std::string>("case_" + std::to_string(i + 1));
        if (value && detail::switchCaseMatches(*variable, *value, scriptingEnums())) {
          match = i;
          break;
        }
      }
    }
    if (running_child_ >= 0 && static_cast<std::size_t>(running_child_) != match) {
      haltChild(static_cast<std::size_t>(running_child_));
    }
    setStatus(NodeStatus::RUNNING);
    const NodeStatus result = children()[match]->executeTick();
    if (result == NodeStatus::RUNNING) {
      running_child_ = static_cast<int>(match);
    } else {
      haltChildren();
      running_child_ = -1;
    }
    return result;
  }
  void halt() override {
    running_child_ = -1;
    ControlNode::halt();
  }

 private:
  int running_child_ = -1;
};

}  // namespace sp::bt
