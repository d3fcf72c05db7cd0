// Parallel thresholds, negative counts included (cf. BT.CPP tests/gtest_parallel.cpp).
#include "bt/controls/parallel_node.h"
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtParallel = BtFixture;

TEST_F(BtParallel, NegativeCountsMeanFromTheEnd) {
  EXPECT_EQ(ParallelNode::threshold(-1, 3), 3);
  EXPECT_EQ(ParallelNode::threshold(-2, 3), 2);
  EXPECT_EQ(ParallelNode::threshold(-5, 3), 0);
  EXPECT_EQ(ParallelNode::threshold(2, 3), 2);
}

TEST_F(BtParallel, DefaultsNeedAllSuccessesAndFailOnTheFirstFailure) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel name="par">
        <Busy name="a" ticks="1"/><Busy name="b" ticks="3"/>
      </Parallel>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // a done, b still running
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["a"].starts, 1);  // a completed and is not ticked again
  EXPECT_EQ(counters["a"].running_ticks, 1);
  EXPECT_TRUE(allIdle(tree));

  factory.clearRegisteredBehaviorTrees();
  Tree failing = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="Failing">
      <Parallel name="par2">
        <Busy name="slow" ticks="5"/><Busy name="bad" ticks="1" succeed="false"/>
      </Parallel>
    </BehaviorTree></root>)");
  EXPECT_EQ(failing.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(failing.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(counters["slow"].halts, 1);
  EXPECT_TRUE(allIdle(failing));
}

TEST_F(BtParallel, SuccessCountOneHaltsTheOthersOnTheFirstSuccess) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel name="race" success_count="1" failure_count="-1">
        <Busy name="slow" ticks="4"/><Busy name="fast" ticks="1"/><Busy name="mid" ticks="2"/>
      </Parallel>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["slow"].halts, 1);
  EXPECT_EQ(counters["mid"].halts, 1);  // started in tick 1, halted when "fast" succeeded
  EXPECT_EQ(counters["mid"].running_ticks, 0);  // not reached in tick 2: the race was decided
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtParallel, FailureCountTwoToleratesOneFailure) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel name="par" success_count="2" failure_count="2">
        <AlwaysFailure name="f1"/><Busy name="ok1" ticks="1"/><Busy name="ok2" ticks="2"/>
      </Parallel>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtParallel, FailsAsSoonAsTheSuccessThresholdIsUnreachable) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel name="par" success_count="-1" failure_count="3">
        <Busy name="long" ticks="9"/><AlwaysFailure/><AlwaysSuccess/>
      </Parallel>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // 3 successes needed, 1 child failed
  EXPECT_EQ(counters["long"].halts, 1);
}

TEST_F(BtParallel, ThresholdAboveChildrenIsARuntimeError) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel success_count="3"><AlwaysSuccess/><AlwaysSuccess/></Parallel>
    </BehaviorTree></root>)");
  EXPECT_THROW(tree.tickOnce(), RuntimeError);
}

TEST_F(BtParallel, SuccessCountFromBlackboard) {
  auto board = Blackboard::create();
  ASSERT_TRUE(board->set("need", 1));
  factory.registerBehaviorTreeFromText(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Parallel success_count="{need}"><AlwaysFailure/><AlwaysSuccess/></Parallel>
    </BehaviorTree></root>)");
  Tree tree = factory.createTree("MainTree", board);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // failure_count 1 reached first
}

}  // namespace
}  // namespace sp::bt::test
