// SubTree blackboards and remapping (cf. BT.CPP tests/gtest_subtree.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

class BtSubTree : public BtFixture {
 protected:
  BtSubTree() {
    factory.registerSimpleAction(
        "CopyInt",
        [](TreeNode& node) {
          const Expected<int> in = node.getInput<int>("in");
          if (!in) return NodeStatus::FAILURE;
          return node.setOutput("out", *in + 1) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
        },
        {InputPort<int>("in", ""), OutputPort<int>("out", "")});
  }
};

TEST_F(BtSubTree, RemappedPortsShareEntriesWithTheParent) {
  Tree tree = load(R"(
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <Sequence>
          <SetBlackboard value="41" output_key="parent_in"/>
          <SubTree ID="Increment" name="inc" in="{parent_in}" out="{parent_out}"/>
        </Sequence>
      </BehaviorTree>
      <BehaviorTree ID="Increment">
        <Sequence>
          <CopyInt in="{in}" out="{out}"/>
          <CopyInt in="{out}" out="{scratch}"/>
        </Sequence>
      </BehaviorTree>
    </root>)");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("parent_out").value(), 42);
  EXPECT_FALSE(tree.rootBlackboard()->contains("scratch"));  // the subtree's own entry
  ASSERT_EQ(tree.subtrees().size(), 2u);
  EXPECT_EQ(tree.subtrees()[1].instance_path, "MainTree/Sequence/inc");
  EXPECT_EQ(tree.subtrees()[1].blackboard->get<int>("scratch").value(), 43);
}

TEST_F(BtSubTree, LiteralsAndSameNameRemapping) {
  Tree tree = load(R"(
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <SubTree ID="Inner" in="9" out="{=}"/>
      </BehaviorTree>
      <BehaviorTree ID="Inner"><CopyInt in="{in}" out="{out}"/></BehaviorTree>
    </root>)");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("out").value(), 10);
  EXPECT_FALSE(tree.rootBlackboard()->contains("in"));
}

TEST_F(BtSubTree, AutoremapSharesEveryPublicKey) {
  Tree tree = load(R"(
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <Sequence>
          <SetBlackboard value="1" output_key="x"/>
          <SubTree ID="Inner" _autoremap="true"/>
        </Sequence>
      </BehaviorTree>
      <BehaviorTree ID="Inner">
        <Sequence>
          <CopyInt in="{x}" out="{y}"/>
          <CopyInt in="{y}" out="{_private}"/>
        </Sequence>
      </BehaviorTree>
    </root>)");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("y").value(), 2);
  EXPECT_FALSE(tree.rootBlackboard()->contains("_private"));
}

TEST_F(BtSubTree, WithoutRemappingTheSubtreeIsIsolated) {
  Tree tree = load(R"(
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <Sequence>
          <SetBlackboard value="1" output_key="x"/>
          <SubTree ID="Inner"/>
        </Sequence>
      </BehaviorTree>
      <BehaviorTree ID="Inner"><CopyInt in="{x}" out="{y}"/></BehaviorTree>
    </root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // {x} is not visible inside
}

TEST_F(BtSubTree, HaltReachesTheRunningActionInsideASubtree) {
  flags["go"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree">
        <ReactiveSequence><Flag flag="go"/><SubTree ID="Work"/></ReactiveSequence>
      </BehaviorTree>
      <BehaviorTree ID="Work"><Busy name="job" ticks="9"/></BehaviorTree>
    </root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["go"] = false;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(counters["job"].halts, 1);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtSubTree, UnknownAndRecursiveSubtreesAreLoadErrorsWithTheLine) {
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
  <BehaviorTree ID="A">
    <SubTree ID="Missing"/>
  </BehaviorTree>
  <BehaviorTree ID="B"><Sequence><SubTree ID="C"/></Sequence></BehaviorTree>
  <BehaviorTree ID="C"><SubTree ID="B"/></BehaviorTree>
</root>)");
  try {
    static_cast<void>(factory.createTree("A"));
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.reason().find("unknown BehaviorTree ID 'Missing'"), std::string::npos);
  }
  try {
    static_cast<void>(factory.createTree("B"));
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_NE(e.reason().find("recursive SubTree: B -> C -> B"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sp::bt::test
