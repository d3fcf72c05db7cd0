// ReactiveSequence and ReactiveFallback (cf. BT.CPP tests/gtest_reactive.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtReactive = BtFixture;

TEST_F(BtReactive, SequenceConditionTurningFalseHaltsTheRunningAction) {
  flags["battery_ok"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <ReactiveSequence name="root">
        <Flag name="battery" flag="battery_ok"/>
        <Busy name="drive" ticks="10"/>
      </ReactiveSequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(condition_ticks["battery_ok"], 2);  // checked at every tick
  flags["battery_ok"] = false;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(counters["drive"].halts, 1);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtReactive, SequenceSucceedsWhenTheActionCompletes) {
  flags["ok"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <ReactiveSequence name="root"><Flag flag="ok"/><Busy name="act" ticks="1"/></ReactiveSequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["act"].halts, 0);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtReactive, FallbackHigherPriorityChildPreemptsTheRunningOne) {
  flags["at_goal"] = false;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <ReactiveFallback name="root">
        <Flag name="goal_reached" flag="at_goal"/>
        <Busy name="approach" ticks="10"/>
      </ReactiveFallback>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["at_goal"] = true;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["approach"].halts, 1);
  EXPECT_EQ(condition_ticks["at_goal"], 3);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtReactive, SequenceHaltsARunningChildWhenAnEarlierOneStartsRunning) {
  flags["ok"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <ReactiveSequence name="root">
        <Fallback name="guard"><Flag flag="ok"/><Busy name="recover" ticks="5"/></Fallback>
        <Busy name="main" ticks="5"/>
      </ReactiveSequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["ok"] = false;  // the guard now runs "recover": "main" must stop
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["main"].halts, 1);
  EXPECT_EQ(counters["recover"].starts, 1);
  EXPECT_EQ(statuses(tree)["main"], NodeStatus::IDLE);
}

}  // namespace
}  // namespace sp::bt::test
