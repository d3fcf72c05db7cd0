// IfThenElse and WhileDoElse (cf. BT.CPP tests/gtest_if_then_else.cpp, gtest_while_do_else.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtIfThenElse = BtFixture;

constexpr const char* kIfThenElse = R"(
  <root BTCPP_format="4"><BehaviorTree ID="MainTree">
    <IfThenElse name="ite">
      <Flag name="cond" flag="c"/>
      <Busy name="then" ticks="1"/>
      <Busy name="else" ticks="1"/>
    </IfThenElse>
  </BehaviorTree></root>)";

TEST_F(BtIfThenElse, ConditionChoosesTheBranchOnce) {
  flags["c"] = true;
  Tree tree = load(kIfThenElse);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["c"] = false;  // not reactive: the then-branch keeps running
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(condition_ticks["c"], 1);
  EXPECT_EQ(counters["then"].starts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["else"].starts, 1);
}

TEST_F(BtIfThenElse, TwoChildrenFailWhenTheConditionFails) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <IfThenElse><AlwaysFailure/><AlwaysSuccess/></IfThenElse>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(BtIfThenElse, WhileDoElseHaltsTheBranchWhenTheConditionChanges) {
  flags["c"] = true;
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <WhileDoElse name="wde">
        <Flag name="cond" flag="c"/>
        <Busy name="do" ticks="5"/>
        <Busy name="else" ticks="5"/>
      </WhileDoElse>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  flags["c"] = false;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["do"].halts, 1);
  EXPECT_EQ(counters["else"].starts, 1);
  flags["c"] = true;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["else"].halts, 1);
  EXPECT_EQ(counters["do"].starts, 2);
}

}  // namespace
}  // namespace sp::bt::test
