// The BT.CPP v4 built-ins added for issue 15: TryCatch, ParallelAll, Switch2-6, LoopInt/Double/
// String/Bool, UnsetBlackboard, SequenceStar, AsyncSequence/AsyncFallback, WasEntryUpdated,
// SkipUnlessUpdated/WaitValueUpdate (cf. BT.CPP tests/gtest_try_catch.cpp, gtest_switch.cpp,
// gtest_loop.cpp, gtest_updates.cpp, gtest_parallel.cpp).
#include <deque>

#include "bt/decorators/loop_node.h"
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtBuiltinsV4 = BtFixture;

TEST_F(BtBuiltinsV4, TryCatchRunsTheCatchChildAfterAFailureThenFails) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <TryCatch>
      <Busy name="first" ticks="0"/>
      <Busy name="second" ticks="1" succeed="false"/>
      <Busy name="cleanup" ticks="1"/>
    </TryCatch></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // second running
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // second failed -> cleanup started
  EXPECT_EQ(counters["cleanup"].starts, 1);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // cleanup done: FAILURE whatever its status
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtBuiltinsV4, TryCatchSucceedsWithoutTheCatchChild) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <TryCatch><AlwaysSuccess/><AlwaysSuccess/><Busy name="cleanup" ticks="0"/></TryCatch>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["cleanup"].starts, 0);
}

TEST_F(BtBuiltinsV4, TryCatchOnHaltRunsTheCatchChildWhenAsked) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <TryCatch catch_on_halt="true"><Busy name="work" ticks="5"/><Busy name="cleanup" ticks="0"/></TryCatch>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  tree.haltTree();
  EXPECT_EQ(counters["work"].halts, 1);
  EXPECT_EQ(counters["cleanup"].starts, 1);
  EXPECT_TRUE(allIdle(tree));
}

TEST_F(BtBuiltinsV4, TryCatchNeedsTwoChildren) {
  EXPECT_THROW(load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <TryCatch><AlwaysSuccess/></TryCatch></BehaviorTree></root>)"), LoadError);
}

TEST_F(BtBuiltinsV4, ParallelAllWaitsForEveryChild) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <ParallelAll max_failures="2">
      <Busy name="a" ticks="0" succeed="false"/>
      <Busy name="b" ticks="2"/>
      <Busy name="c" ticks="1" succeed="false"/>
    </ParallelAll></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // c failed (2 failures), b still running
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // all done, 2 >= max_failures
  EXPECT_EQ(counters["a"].starts, 1);  // a completed child is not ticked again
  factory.clearRegisteredBehaviorTrees();  // load() builds the only tree
  Tree one_failure = load(R"(<root BTCPP_format="4"><BehaviorTree ID="U">
    <ParallelAll max_failures="2"><Busy name="x" ticks="0" succeed="false"/><AlwaysSuccess/></ParallelAll>
    </BehaviorTree></root>)");
  EXPECT_EQ(one_failure.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtBuiltinsV4, SwitchPicksTheMatchingCaseOrTheDefault) {
  for (const auto& [value, expected] : std::vector<std::pair<std::string, std::string>>{
           {"1", "one"}, {"42", "answer"}, {"42.0", "answer"}, {"7", "default"}}) {
    BehaviorTreeFactory f(clock);
    std::map<std::string, ActionCounters> c;
    f.registerNodeType<CountingAction>("Busy", &c);
    Tree tree = f.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
      <Sequence>
        <SetBlackboard output_key="v" value=")" + value + R"("/>
        <Switch2 variable="{v}" case_1="1" case_2="42">
          <Busy name="one" ticks="0"/><Busy name="answer" ticks="0"/><Busy name="default" ticks="0"/>
        </Switch2>
      </Sequence></BehaviorTree></root>)");
    EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
    EXPECT_EQ(c[expected].starts, 1) << value;
    EXPECT_EQ(c.size(), 1u) << value;
  }
}

TEST_F(BtBuiltinsV4, SwitchHaltsTheRunningCaseWhenTheVariableChanges) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Switch3 variable="{v}" case_1="a" case_2="b" case_3="c">
      <Busy name="A" ticks="5"/><Busy name="B" ticks="5"/><Busy name="C" ticks="5"/><Busy name="D" ticks="5"/>
    </Switch3></BehaviorTree></root>)");
  ASSERT_TRUE(tree.rootBlackboard()->set("v", std::string("a")));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_TRUE(tree.rootBlackboard()->set("v", std::string("c")));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["A"].halts, 1);
  EXPECT_EQ(counters["C"].starts, 1);
}

TEST_F(BtBuiltinsV4, SwitchChildCountIsCasesPlusDefault) {
  EXPECT_THROW(load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Switch2 variable="x" case_1="a" case_2="b"><AlwaysSuccess/><AlwaysSuccess/></Switch2>
    </BehaviorTree></root>)"), LoadError);
  for (int n = 4; n <= 6; ++n) EXPECT_EQ(factory.manifest("Switch" + std::to_string(n))->min_children, n + 1);
}

TEST_F(BtBuiltinsV4, LoopIntPopsOneValuePerIteration) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="sum := 0"/>
      <LoopInt queue="1;2;3" value="{v}"><Script code="sum += v"/></LoopInt>
    </Sequence></BehaviorTree></root>)");
  NodeStatus status = NodeStatus::RUNNING;
  int ticks = 0;
  while (status == NodeStatus::RUNNING && ticks < 10) {
    status = tree.tickOnce();
    ++ticks;
  }
  EXPECT_EQ(status, NodeStatus::SUCCESS);
  EXPECT_EQ(ticks, 4);  // three iterations (RUNNING), then the empty queue: if_empty SUCCESS
  EXPECT_EQ(tree.rootBlackboard()->get<int>("sum").value(), 6);
}

TEST_F(BtBuiltinsV4, LoopStopsOnFailureAndHonoursIfEmpty) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <LoopDouble queue="0.5;1.5" value="{x}"><ScriptCondition code="x &lt; 1"/></LoopDouble>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  factory.clearRegisteredBehaviorTrees();  // load() builds the only tree
  Tree empty = load(R"(<root BTCPP_format="4"><BehaviorTree ID="U">
    <LoopString queue="{names}" if_empty="SKIPPED" value="{n}"><AlwaysSuccess/></LoopString>
    </BehaviorTree></root>)");
  ASSERT_TRUE(empty.rootBlackboard()->set("names", std::string("")));
  EXPECT_EQ(empty.tickOnce(), NodeStatus::SKIPPED);
}

TEST_F(BtBuiltinsV4, LoopConsumesASharedQueueInPlace) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <LoopBool queue="{q}" value="{b}"><AlwaysSuccess/></LoopBool></BehaviorTree></root>)");
  SharedQueue<bool> queue = std::make_shared<std::deque<bool>>(std::deque<bool>{true, false});
  ASSERT_TRUE(tree.rootBlackboard()->set("q", queue));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(queue->size(), 1u);
  EXPECT_TRUE(tree.rootBlackboard()->get<bool>("b").value());
}

TEST_F(BtBuiltinsV4, LoopLiteralIsCheckedAtLoad) {
  try {
    load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <LoopInt queue="1;two" value="{v}"><AlwaysSuccess/></LoopInt></BehaviorTree></root>)");
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.reason().find("port 'queue': cannot convert \"two\" to int"), std::string::npos) << e.what();
  }
}

TEST_F(BtBuiltinsV4, UnsetBlackboardRemovesTheEntry) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <SetBlackboard output_key="k" value="1"/>
      <UnsetBlackboard key="k"/>
      <UnsetBlackboard key="never_set"/>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_FALSE(tree.rootBlackboard()->contains("k"));
}

TEST_F(BtBuiltinsV4, SequenceStarIsSequenceWithMemory) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <SequenceStar><Busy name="a" ticks="0"/><Busy name="b" ticks="1" succeed="false"/></SequenceStar>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);  // with memory: resumes at b, a not re-run
  EXPECT_EQ(counters["a"].starts, 1);
  EXPECT_EQ(counters["b"].starts, 2);
}

TEST_F(BtBuiltinsV4, AsyncSequenceYieldsBetweenSynchronousChildren) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <AsyncSequence><Busy name="a" ticks="0"/><Busy name="b" ticks="0"/><Busy name="c" ticks="0"/></AsyncSequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["b"].starts, 0);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["c"].starts, 1);
  factory.clearRegisteredBehaviorTrees();  // load() builds the only tree
  Tree fallback = load(R"(<root BTCPP_format="4"><BehaviorTree ID="U">
    <AsyncFallback><AlwaysFailure/><AlwaysSuccess/></AsyncFallback></BehaviorTree></root>)");
  EXPECT_EQ(fallback.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(fallback.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtBuiltinsV4, WasEntryUpdatedSeesEachWriteOnce) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <WasEntryUpdated entry="{x}"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // no entry
  ASSERT_TRUE(tree.rootBlackboard()->set<int>("x", 1));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);  // not written since
  ASSERT_TRUE(tree.rootBlackboard()->set<int>("x", 1));  // same value, still a write
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtBuiltinsV4, SkipUnlessUpdatedAndWaitValueUpdate) {
  Tree skip = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <SkipUnlessUpdated entry="x"><Busy name="s" ticks="0"/></SkipUnlessUpdated></BehaviorTree></root>)");
  ASSERT_TRUE(skip.rootBlackboard()->set<int>("x", 1));
  EXPECT_EQ(skip.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(skip.tickOnce(), NodeStatus::SKIPPED);
  factory.clearRegisteredBehaviorTrees();  // load() builds the only tree
  Tree wait = load(R"(<root BTCPP_format="4"><BehaviorTree ID="U">
    <WaitValueUpdate entry="{y}"><Busy name="w" ticks="0"/></WaitValueUpdate></BehaviorTree></root>)");
  EXPECT_EQ(wait.tickOnce(), NodeStatus::RUNNING);
  ASSERT_TRUE(wait.rootBlackboard()->set<int>("y", 3));
  EXPECT_EQ(wait.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["w"].starts, 1);
}

}  // namespace
}  // namespace sp::bt::test
