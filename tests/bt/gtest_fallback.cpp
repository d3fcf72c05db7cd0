// Fallback (cf. BT.CPP tests/gtest_fallback.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtFallback = BtFixture;

TEST_F(BtFallback, FirstSuccessStopsAndLaterChildrenAreNotTicked) {
  flags["a"] = false;
  flags["b"] = true;
  flags["c"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Fallback name="fb"><Flag flag="a"/><Flag flag="b"/><Flag flag="c"/></Fallback>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(condition_ticks["a"], 1);
  EXPECT_EQ(condition_ticks["b"], 1);
  EXPECT_EQ(condition_ticks["c"], 0);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtFallback, AllChildrenFailing) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Fallback name="fb"><AlwaysFailure/><Flag flag="off"/></Fallback>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtFallback, RunningChildIsResumedNotTheEarlierOnes) {
  flags["door_open"] = false;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Fallback name="fb">
        <Flag name="is_open" flag="door_open"/>
        <Busy name="open_door" ticks="2"/>
      </Fallback>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["door_open"] = true;  // not re-checked by a plain Fallback
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(condition_ticks["door_open"], 1);
  EXPECT_EQ(counters["open_door"].halts, 0);
}

TEST_F(BtFallback, HaltResetsTheIndex) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Fallback name="fb"><Flag flag="x"/><Busy name="work" ticks="5"/></Fallback>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(counters["work"].halts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(condition_ticks["x"], 2);
}

}  // namespace
}  // namespace sp::bt::test
