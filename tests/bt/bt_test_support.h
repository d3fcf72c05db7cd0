// Shared doubles for the behavior-tree tests: a stateful action that runs for a number of ticks
// and counts its starts and halts, and a fixture holding a SimClock, a factory and switchable
// conditions (the way BT.CPP's tests use their TestNode / SwitchCondition helpers).
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "bt/behavior_tree.h"
#include "common/clock.h"

namespace sp::bt::test {

struct ActionCounters {
  int starts = 0;
  int running_ticks = 0;
  int halts = 0;
};

/// RUNNING for `ticks` ticks after the start tick, then SUCCESS (or FAILURE when succeed=false).
class CountingAction : public StatefulActionNode {
 public:
  CountingAction(const std::string& name, const NodeConfig& config,
                 std::map<std::string, ActionCounters>* counters)
      : StatefulActionNode(name, config), counters_(counters) {}

  static PortsList providedPorts() {
    return {InputPort<int>("ticks", 1, "RUNNING ticks before completing"),
            InputPort<bool>("succeed", true, "complete with SUCCESS (else FAILURE)")};
  }

  NodeStatus onStart() override {
    ++(*counters_)[name()].starts;
    remaining_ = requireInput<int>("ticks");
    return remaining_ > 0 ? NodeStatus::RUNNING : finish();
  }
  NodeStatus onRunning() override {
    ++(*counters_)[name()].running_ticks;
    return --remaining_ > 0 ? NodeStatus::RUNNING : finish();
  }
  void onHalted() override { ++(*counters_)[name()].halts; }

 private:
  NodeStatus finish() const {
    return requireInput<bool>("succeed") ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }
  std::map<std::string, ActionCounters>* counters_;
  int remaining_ = 0;
};

class BtFixture : public ::testing::Test {
 protected:
  BtFixture() {
    factory.registerNodeType<CountingAction>("Busy", &counters);
    factory.registerSimpleCondition(
        "Flag",
        [this](TreeNode& node) {
          const std::string key = node.getInput<std::string>("flag").value();
          ++condition_ticks[key];
          return flags[key] ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
        },
        {InputPort<std::string>("flag", "name of the switch in BtFixture::flags")});
  }

  Tree load(const std::string& xml) { return factory.createTreeFromText(xml); }

  /// Status of every node, keyed by node name (names are unique in the test trees).
  static std::map<std::string, NodeStatus> statuses(const Tree& tree) {
    std::map<std::string, NodeStatus> out;
    visitNodes(tree, [&out](const NodeInfo& info) { out[info.name] = info.status; });
    return out;
  }

  static bool allIdle(const Tree& tree) {
    bool idle = true;
    visitNodes(tree, [&idle](const NodeInfo& info) {
      idle = idle && info.status == NodeStatus::IDLE;
    });
    return idle;
  }

  sp::SimClock clock;
  BehaviorTreeFactory factory{clock};
  std::map<std::string, ActionCounters> counters;
  std::map<std::string, bool> flags;
  std::map<std::string, int> condition_ticks;
};

}  // namespace sp::bt::test
