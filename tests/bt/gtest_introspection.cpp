// Introspection for the HUD and `tree check`: node visits, the active branch, the tree dump.
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtIntrospection = BtFixture;

constexpr const char* kTree = R"(<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <ReactiveSequence name="root">
      <Flag name="healthy" flag="ok"/>
      <Fallback name="drive">
        <Flag name="stopped" flag="stop"/>
        <SubTree ID="Cruise" name="cruise" speed="{target}"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Cruise">
    <Timeout msec="500"><Busy name="follow" ticks="3"/></Timeout>
  </BehaviorTree>
</root>)";

TEST_F(BtIntrospection, VisitsEveryNodeWithDepthAndType) {
  Tree tree = load(kTree);
  std::vector<std::string> lines;
  visitNodes(tree, [&lines](const NodeInfo& info) {
    lines.push_back(std::to_string(info.depth) + " " + info.name + " " +
                    std::string(toStr(info.type)));
  });
  const std::vector<std::string> expected = {
      "0 root Control",   "1 healthy Condition", "1 drive Control",  "2 stopped Condition",
      "2 cruise SubTree", "3 Timeout Decorator", "4 follow Action"};
  EXPECT_EQ(lines, expected);
}

TEST_F(BtIntrospection, ActiveBranchFollowsTheRunningPath) {
  flags["ok"] = true;
  Tree tree = load(kTree);
  EXPECT_TRUE(activeBranch(tree).empty());
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(formatBranch(activeBranch(tree)), "root > drive > cruise > Timeout > follow [RUNNING]");
  flags["ok"] = false;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  // Completed tick: the branch is the last node ticked, with its result.
  EXPECT_EQ(formatBranch(activeBranch(tree)), "root > healthy [FAILURE]");
}

TEST_F(BtIntrospection, DescribeListsNodesPortsAndLines) {
  Tree tree = load(kTree);
  const std::string dump = describe(tree);
  EXPECT_NE(dump.find("BehaviorTree MainTree\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("  ReactiveSequence \"root\" (Control, line 3)\n"), std::string::npos) << dump;
  EXPECT_NE(dump.find("    Flag \"healthy\" (Condition, line 4)  flag=ok\n"), std::string::npos)
      << dump;
  EXPECT_NE(dump.find("SubTree -> Cruise \"cruise\" (SubTree, line 7)  speed={target}"),
            std::string::npos)
      << dump;
  EXPECT_NE(dump.find("Timeout (Decorator, line 12)  msec=500"), std::string::npos) << dump;
  EXPECT_NE(dump.find("Busy \"follow\" (Action, line 12)  succeed=true (default) ticks=3"),
            std::string::npos)
      << dump;
}

}  // namespace
}  // namespace sp::bt::test
