// Property tests on random trees (rapidcheck):
//   - a tree of AlwaysSuccess / AlwaysFailure leaves returns the value of the boolean formula it
//     encodes, in one tick, and leaves every node IDLE;
//   - with multi-tick actions, no tick returns IDLE and halting leaves every node IDLE with
//     every started-but-unfinished action halted exactly once.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

struct Generated {
  std::string xml;
  bool value = false;  ///< logical result (synchronous trees only)
};

/// Draws a random node of depth <= `depth`. With `async`, leaves may be multi-tick actions.
Generated randomNode(int depth, bool async, int& next_id) {
  const int leaf_kinds = async ? 3 : 2;
  const int kind = depth == 0 ? *rc::gen::inRange(0, leaf_kinds)
                              : *rc::gen::inRange(0, leaf_kinds + 9);
  if (kind == 0) return {"<AlwaysSuccess/>", true};
  if (kind == 1) return {"<AlwaysFailure/>", false};
  if (kind == 2 && async) {
    const int ticks = *rc::gen::inRange(0, 4);
    const bool succeed = *rc::gen::arbitrary<bool>();
    return {"<Busy name=\"a" + std::to_string(next_id++) + "\" ticks=\"" + std::to_string(ticks) +
                "\" succeed=\"" + (succeed ? "true" : "false") + "\"/>",
            succeed};
  }
  const int op = kind - leaf_kinds;
  const auto children = [&](int count, bool conjunction) {
    Generated out{"", conjunction};
    for (int i = 0; i < count; ++i) {
      const Generated child = randomNode(depth - 1, async, next_id);
      out.xml += child.xml;
      out.value = conjunction ? (out.value && child.value) : (out.value || child.value);
    }
    return out;
  };
  const int count = *rc::gen::inRange(1, 4);
  const auto wrap = [](const std::string& tag, const std::string& attributes, const Generated& g,
                       bool value) {
    return Generated{"<" + tag + attributes + ">" + g.xml + "</" + tag + ">", value};
  };
  switch (op) {
    case 0: { const auto g = children(count, true); return wrap("Sequence", "", g, g.value); }
    case 1: { const auto g = children(count, true); return wrap("ReactiveSequence", "", g, g.value); }
    case 2: { const auto g = children(count, true); return wrap("SequenceWithMemory", "", g, g.value); }
    case 3: { const auto g = children(count, false); return wrap("Fallback", "", g, g.value); }
    case 4: { const auto g = children(count, false); return wrap("ReactiveFallback", "", g, g.value); }
    case 5: { const auto g = children(count, true); return wrap("Parallel", "", g, g.value); }
    case 6: {
      const auto g = children(count, false);
      return wrap("Parallel", R"( success_count="1" failure_count="-1")", g, g.value);
    }
    case 7: { const auto g = children(1, true); return wrap("Inverter", "", g, !g.value); }
    default: {
      const bool force_success = *rc::gen::arbitrary<bool>();
      const auto g = children(1, true);
      return wrap(force_success ? "ForceSuccess" : "ForceFailure", "", g, force_success);
    }
  }
}

std::string document(const std::string& body) {
  return R"(<root BTCPP_format="4"><BehaviorTree ID="MainTree">)" + body + "</BehaviorTree></root>";
}

bool everyNodeIdle(const Tree& tree) {
  bool idle = true;
  visitNodes(tree, [&idle](const NodeInfo& info) { idle = idle && info.status == NodeStatus::IDLE; });
  return idle;
}

RC_GTEST_PROP(BtProperties, SynchronousTreesEvaluateTheirFormula, ()) {
  int next_id = 0;
  const Generated generated = randomNode(*rc::gen::inRange(0, 5), false, next_id);
  sp::SimClock clock;
  BehaviorTreeFactory factory(clock);
  Tree tree = factory.createTreeFromText(document(generated.xml));
  const NodeStatus status = tree.tickOnce();
  RC_ASSERT(status == (generated.value ? NodeStatus::SUCCESS : NodeStatus::FAILURE));
  RC_ASSERT(everyNodeIdle(tree));
}

RC_GTEST_PROP(BtProperties, TicksNeverReturnIdleAndHaltLeavesEveryNodeIdle, ()) {
  int next_id = 0;
  const Generated generated = randomNode(*rc::gen::inRange(1, 5), true, next_id);
  sp::SimClock clock;
  BehaviorTreeFactory factory(clock);
  std::map<std::string, ActionCounters> counters;
  factory.registerNodeType<CountingAction>("Busy", &counters);
  Tree tree = factory.createTreeFromText(document(generated.xml));

  const int ticks = *rc::gen::inRange(1, 8);
  for (int i = 0; i < ticks; ++i) RC_ASSERT(tree.tickOnce() != NodeStatus::IDLE);
  std::vector<std::string> running;
  visitNodes(tree, [&running](const NodeInfo& info) {
    if (info.type == NodeType::Action && info.status == NodeStatus::RUNNING) {
      running.push_back(info.name);
    }
  });
  std::map<std::string, int> halts_before;
  for (const auto& [name, c] : counters) halts_before[name] = c.halts;

  tree.haltTree();
  RC_ASSERT(everyNodeIdle(tree));
  for (const std::string& name : running) RC_ASSERT(counters[name].halts == halts_before[name] + 1);
  int total_halts = 0;
  int total_before = 0;
  for (const auto& [name, c] : counters) total_halts += c.halts;
  for (const auto& [name, h] : halts_before) total_before += h;
  RC_ASSERT(total_halts - total_before == static_cast<int>(running.size()));  // only RUNNING ones
}

}  // namespace
}  // namespace sp::bt::test
