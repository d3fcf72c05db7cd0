// Decorators and the time-based built-ins on the injected clock
// (cf. BT.CPP tests/gtest_decorator.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtDecorators = BtFixture;

std::string wrap(const std::string& body) {
  return R"(<root BTCPP_format="4"><BehaviorTree ID="MainTree">)" + body +
         "</BehaviorTree></root>";
}

TEST_F(BtDecorators, InverterAndForce) {
  EXPECT_EQ(load(wrap("<Inverter><AlwaysSuccess/></Inverter>")).tickOnce(), NodeStatus::FAILURE);
  factory.clearRegisteredBehaviorTrees();
  EXPECT_EQ(load(wrap("<Inverter><AlwaysFailure/></Inverter>")).tickOnce(), NodeStatus::SUCCESS);
  factory.clearRegisteredBehaviorTrees();
  EXPECT_EQ(load(wrap("<ForceSuccess><AlwaysFailure/></ForceSuccess>")).tickOnce(),
            NodeStatus::SUCCESS);
  factory.clearRegisteredBehaviorTrees();
  EXPECT_EQ(load(wrap("<ForceFailure><AlwaysSuccess/></ForceFailure>")).tickOnce(),
            NodeStatus::FAILURE);
  factory.clearRegisteredBehaviorTrees();
  Tree running = load(wrap(R"(<Inverter><Busy name="b" ticks="1"/></Inverter>)"));
  EXPECT_EQ(running.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(running.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(BtDecorators, RetryMakesAllAttemptsWithinOneTick) {
  Tree tree = load(wrap(R"(
    <RetryUntilSuccessful num_attempts="3"><Busy name="try" ticks="0" succeed="false"/>
    </RetryUntilSuccessful>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(counters["try"].starts, 3);
}

TEST_F(BtDecorators, RetryStopsAtTheFirstSuccess) {
  int calls = 0;
  factory.registerSimpleAction("FlakyTwice", [&calls](TreeNode&) {
    return ++calls < 3 ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
  });
  Tree tree = load(wrap(R"(
    <RetryUntilSuccessful num_attempts="5"><FlakyTwice/></RetryUntilSuccessful>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(calls, 3);
}

TEST_F(BtDecorators, RetryForeverTakesOneAttemptPerTick) {
  Tree tree = load(wrap(R"(
    <RetryUntilSuccessful num_attempts="-1"><AlwaysFailure/></RetryUntilSuccessful>)"));
  for (int i = 0; i < 5; ++i) EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
}

TEST_F(BtDecorators, RepeatCountsSuccessfulCycles) {
  Tree tree = load(wrap(R"(<Repeat num_cycles="3"><Busy name="lap" ticks="1"/></Repeat>)"));
  EXPECT_EQ(tree.tickWhileRunning(100), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["lap"].starts, 3);
  factory.clearRegisteredBehaviorTrees();
  Tree failing = load(wrap(R"(<Repeat num_cycles="3"><AlwaysFailure/></Repeat>)"));
  EXPECT_EQ(failing.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(BtDecorators, KeepRunningUntilFailure) {
  int calls = 0;
  factory.registerSimpleAction("ThreeGood", [&calls](TreeNode&) {
    return ++calls <= 3 ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  });
  Tree tree = load(wrap("<KeepRunningUntilFailure><ThreeGood/></KeepRunningUntilFailure>"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(BtDecorators, TimeoutHaltsTheChildOnTheInjectedClock) {
  Tree tree = load(wrap(R"(<Timeout msec="250"><Busy name="slow" ticks="100"/></Timeout>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // t = 0: deadline 0.25 s
  clock.advance_s(0.2);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["slow"].halts, 0);
  clock.advance_s(0.05);  // exactly 250 ms
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(counters["slow"].halts, 1);
  EXPECT_TRUE(allIdle(tree));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // a fresh deadline
  EXPECT_EQ(counters["slow"].starts, 2);
}

TEST_F(BtDecorators, TimeoutLetsAFastChildFinish) {
  Tree tree = load(wrap(R"(<Timeout msec="100"><Busy name="quick" ticks="2"/></Timeout>)"));
  EXPECT_EQ(tree.tickWhileRunning(10, [this] { clock.advance_s(0.01); }), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["quick"].halts, 0);
}

TEST_F(BtDecorators, DelayWaitsBeforeTickingTheChild) {
  Tree tree = load(wrap(R"(<Delay delay_msec="100"><Busy name="later" ticks="0"/></Delay>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  clock.advance_s(0.099);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["later"].starts, 0);
  clock.advance_s(0.001);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["later"].starts, 1);
}

TEST_F(BtDecorators, SleepRunsForItsDurationOfSimulatedTime) {
  Tree tree = load(wrap(R"(<Sequence><Sleep msec="30"/><Busy name="after" ticks="0"/></Sequence>)"));
  int ticks = 0;
  const NodeStatus result = tree.tickWhileRunning(100, [&] {
    ++ticks;
    clock.advance_s(0.01);
  });
  EXPECT_EQ(result, NodeStatus::SUCCESS);
  EXPECT_EQ(ticks, 3);  // 30 ms at 10 ms per tick
  EXPECT_DOUBLE_EQ(clock.now_s(), 0.03);
}

TEST_F(BtDecorators, RunOnceThenSkipOrRepeatTheResult) {
  Tree skip = load(wrap(R"(<RunOnce><Busy name="init" ticks="1"/></RunOnce>)"));
  EXPECT_EQ(skip.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(skip.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(skip.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(counters["init"].starts, 1);
  factory.clearRegisteredBehaviorTrees();
  Tree keep = load(wrap(R"(<RunOnce then_skip="false"><AlwaysFailure/></RunOnce>)"));
  EXPECT_EQ(keep.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(keep.tickOnce(), NodeStatus::FAILURE);
}

}  // namespace
}  // namespace sp::bt::test
