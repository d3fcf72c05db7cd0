// Sequence and SequenceWithMemory (cf. BT.CPP tests/gtest_sequence.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtSequence = BtFixture;

TEST_F(BtSequence, AllChildrenSucceedInOneTick) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Sequence name="seq"><AlwaysSuccess name="a"/><AlwaysSuccess name="b"/></Sequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtSequence, RunningChildIsResumedWithoutRetickingEarlierChildren) {
  flags["ok"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Sequence name="seq">
        <Flag name="check" flag="ok"/>
        <Busy name="move" ticks="2"/>
      </Sequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["ok"] = false;  // a plain Sequence does not look back
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(condition_ticks["ok"], 1);
  EXPECT_EQ(counters["move"].starts, 1);
  EXPECT_EQ(counters["move"].halts, 0);
}

TEST_F(BtSequence, FailureRestartsFromTheFirstChild) {
  flags["first"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Sequence name="seq">
        <Flag name="first" flag="first"/>
        <Busy name="move" ticks="1" succeed="false"/>
      </Sequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(allIdle(tree));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(condition_ticks["first"], 2);
}

TEST_F(BtSequence, WithMemoryResumesAtTheFailedChild) {
  flags["first"] = true;
  flags["second"] = false;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <SequenceWithMemory name="seq">
        <Flag name="c1" flag="first"/>
        <Flag name="c2" flag="second"/>
      </SequenceWithMemory>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(allIdle(tree));
  flags["second"] = true;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(condition_ticks["first"], 1);  // not re-ticked: the sequence remembered child 2
  EXPECT_EQ(condition_ticks["second"], 2);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // after SUCCESS it starts over
  EXPECT_EQ(condition_ticks["first"], 2);
}

TEST_F(BtSequence, WithMemoryResumesAtTheRunningChildAfterHalt) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <SequenceWithMemory name="seq">
        <Busy name="leg1" ticks="0"/>
        <Busy name="leg2" ticks="3"/>
      </SequenceWithMemory>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(counters["leg2"].halts, 1);
  EXPECT_TRUE(allIdle(tree));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["leg1"].starts, 1);  // leg1 is done and not repeated
  EXPECT_EQ(counters["leg2"].starts, 2);
}

TEST_F(BtSequence, AllSkippedChildrenMakeTheSequenceSkipped) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Sequence name="outer">
        <RunOnce name="once"><AlwaysSuccess name="init"/></RunOnce>
        <Sequence name="inner">
          <RunOnce name="once2"><AlwaysSuccess name="init2"/></RunOnce>
        </Sequence>
      </Sequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
}

}  // namespace
}  // namespace sp::bt::test
