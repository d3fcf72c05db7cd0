// The scripting language (bt/script.h) on hand-computed expressions, the Script /
// ScriptCondition / Precondition nodes and the pre/post-condition attributes (cf. BT.CPP
// tests/script_parser_test.cpp, gtest_preconditions.cpp, gtest_postconditions.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

ScriptValue run(const std::string& source, Blackboard& board, const ScriptingEnums* enums = nullptr) {
  const Expected<Script> script = Script::parse(source);
  if (!script) throw std::runtime_error("parse error: " + script.error());
  return script->evaluate(board, enums);
}

double number(const std::string& source, Blackboard& board) {
  const ScriptValue v = run(source, board);
  EXPECT_TRUE(v.isNumber()) << source;
  return v.number;
}

std::string parseError(const std::string& source) {
  const Expected<Script> script = Script::parse(source);
  EXPECT_FALSE(script.has_value()) << source;
  return script ? std::string() : script.error();
}

std::string runError(const std::string& source, Blackboard& board) {
  try {
    run(source, board);
  } catch (const RuntimeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << source;
  return {};
}

TEST(BtScript, ArithmeticPrecedenceAndAssociativity) {
  auto board = Blackboard::create();
  EXPECT_DOUBLE_EQ(number("1 + 2 * 3", *board), 7.0);
  EXPECT_DOUBLE_EQ(number("(1 + 2) * 3", *board), 9.0);
  EXPECT_DOUBLE_EQ(number("10 - 4 - 3", *board), 3.0);  // left-associative
  EXPECT_DOUBLE_EQ(number("7 / 2", *board), 3.5);       // no integer division
  EXPECT_DOUBLE_EQ(number("-2 * -3", *board), 6.0);
  EXPECT_DOUBLE_EQ(number("2e3 + 0.5", *board), 2000.5);
  EXPECT_DOUBLE_EQ(number("0x1F + 1", *board), 32.0);
  EXPECT_DOUBLE_EQ(number("6 & 3", *board), 2.0);
  EXPECT_DOUBLE_EQ(number("6 | 3", *board), 7.0);
  EXPECT_DOUBLE_EQ(number("6 ^ 3", *board), 5.0);
  EXPECT_DOUBLE_EQ(number("~0", *board), -1.0);
  EXPECT_DOUBLE_EQ(number("1 + 2; 10 * 2", *board), 20.0);  // the last statement's value
}

TEST(BtScript, ComparisonsLogicAndTernary) {
  auto board = Blackboard::create();
  EXPECT_EQ(number("3 > 2", *board), 1.0);
  EXPECT_EQ(number("1 < 2 < 3", *board), 1.0);  // chained: 1<2 && 2<3
  EXPECT_EQ(number("3 > 2 > 1", *board), 1.0);  // not (3>2)>1
  EXPECT_EQ(number("1 < 3 < 2", *board), 0.0);
  EXPECT_EQ(number("0.1 + 0.2 == 0.3", *board), 1.0);  // float epsilon
  EXPECT_EQ(number("1 + 1 == 2 && 2 != 3", *board), 1.0);
  EXPECT_EQ(number("true || false", *board), 1.0);
  EXPECT_EQ(number("!true", *board), 0.0);
  EXPECT_EQ(number("!(1 > 2)", *board), 1.0);
  EXPECT_EQ(number("2 > 1 ? 10 : 20", *board), 10.0);
  EXPECT_EQ(number("2 < 1 ? 10 : 20", *board), 20.0);
  EXPECT_EQ(run("'abc' < 'abd'", *board).number, 1.0);
  EXPECT_EQ(run("'5' == 5", *board).number, 1.0);  // a string read as a number
}

TEST(BtScript, StringsAndConcatenation) {
  auto board = Blackboard::create();
  EXPECT_EQ(run("'speed' .. 'pilot'", *board).text, "speedpilot");
  EXPECT_EQ(run("'a' + 'b'", *board).text, "ab");
  EXPECT_EQ(run("'n=' .. 3", *board).text, "n=3");
  EXPECT_EQ(run("'x=' .. 1.5", *board).text, "x=1.500000");  // BT.CPP's std::to_string
  EXPECT_NE(runError("'a' - 1", *board).find("operation not permitted: [-] on a string and a number"),
            std::string::npos);
  EXPECT_NE(runError("1 .. 2", *board).find("operation not permitted"), std::string::npos);
}

TEST(BtScript, AssignmentsCreateAndConvertEntries) {
  auto board = Blackboard::create();
  EXPECT_NE(runError("x = 1", *board).find("does not exist; use [:=]"), std::string::npos);
  run("x := 3", *board);
  EXPECT_EQ(board->get<int>("x").value(), 3);  // integral -> long entry, read as int
  run("x += 2; x *= 3; x -= 1", *board);
  EXPECT_EQ(board->get<long>("x").value(), 14);
  EXPECT_NE(runError("x /= 4", *board).find("without loss"), std::string::npos);  // 3.5 into long
  run("y := 1.5; y /= 2", *board);
  EXPECT_DOUBLE_EQ(board->get<double>("y").value(), 0.75);
  run("s := 'ab'; s += 'cd'", *board);
  EXPECT_EQ(board->get<std::string>("s").value(), "abcd");
  EXPECT_NE(runError("s = 3", *board).find("cannot assign a number to the string entry 's'"),
            std::string::npos);
  ASSERT_TRUE(board->set<int>("typed", 1));
  run("typed = 7.0", *board);  // converts to the entry's type
  EXPECT_EQ(board->get<int>("typed").value(), 7);
  run("typed = '42'", *board);  // text through the entry's convertFromString
  EXPECT_EQ(board->get<int>("typed").value(), 42);
  ASSERT_TRUE(board->set<bool>("flag", false));
  EXPECT_NE(runError("flag = 2", *board).find("bool"), std::string::npos);
  run("@root_key := 5", *board);
  EXPECT_EQ(board->get<int>("root_key").value(), 5);
}

TEST(BtScript, EnumsAreNumbers) {
  auto board = Blackboard::create();
  const ScriptingEnums enums{{"RED", 0}, {"GREEN", 1}, {"BLUE", 2}};
  EXPECT_EQ(run("color := BLUE; color == 2", *board, &enums).number, 1.0);
  EXPECT_EQ(run("'GREEN' == 1", *board, &enums).number, 1.0);
}

TEST(BtScript, ParseErrorsGiveThePosition) {
  EXPECT_EQ(parseError(""), "position 0: empty script");
  EXPECT_EQ(parseError("x := "), "position 5: expected an operand (got end of script)");
  EXPECT_EQ(parseError("a + #"), "position 4: invalid token '#'");
  EXPECT_EQ(parseError("1 = 2"), "position 2: the left operand of '=' must be a blackboard entry name");
  EXPECT_EQ(parseError("'open"), "position 0: invalid token '''");
  EXPECT_EQ(parseError("3foo"), "position 0: invalid token '3foo'");
  EXPECT_EQ(parseError("a ? b"), "position 5: expected ':' in a ternary expression (got end of script)");
  EXPECT_NE(parseError(std::string(200, '(') + "1" + std::string(200, ')')).find("nested deeper than 64"),
            std::string::npos);
  EXPECT_NE(parseError(std::string(kMaxScriptChars + 1, '1')).find("longer than"), std::string::npos);
}

TEST(BtScript, EvaluationErrorsNameTheScript) {
  auto board = Blackboard::create();
  EXPECT_EQ(runError("missing + 1", *board), "script 'missing + 1': variable not found: 'missing'");
}

using BtScriptNodes = BtFixture;

TEST_F(BtScriptNodes, ScriptAndScriptCondition) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="count := 0; limit := 3"/>
      <Script code="count += 1; msg := 'n=' .. count"/>
      <ScriptCondition code="count &lt; limit"/>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("count").value(), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("msg").value(), "n=1");
}

TEST_F(BtScriptNodes, ScriptConditionFailsOnFalse) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <ScriptCondition code="1 &gt; 2"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
}

TEST_F(BtScriptNodes, PreconditionNode) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="go := false"/>
      <Precondition if="go" else="SKIPPED"><Busy name="work" ticks="1"/></Precondition>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // the Script succeeded, the rest skipped
  EXPECT_EQ(counters["work"].starts, 0);
  factory.clearRegisteredBehaviorTrees();  // load() builds the only tree
  Tree second = load(R"(<root BTCPP_format="4"><BehaviorTree ID="U">
    <Precondition if="1 == 1"><Busy name="job" ticks="1"/></Precondition></BehaviorTree></root>)");
  EXPECT_EQ(second.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(second.tickOnce(), NodeStatus::SUCCESS);  // not re-evaluated while RUNNING
  EXPECT_EQ(counters["job"].starts, 1);
}

TEST_F(BtScriptNodes, FailureSuccessAndSkipIf) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="a := 1"/>
      <Busy name="skipped" ticks="0" _skipIf="a == 1"/>
      <Busy name="forced" ticks="0" succeed="false" _successIf="a == 1"/>
      <Busy name="ran" ticks="0" _failureIf="a == 2"/>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(counters["skipped"].starts, 0);
  EXPECT_EQ(counters["forced"].starts, 0);
  EXPECT_EQ(counters["ran"].starts, 1);

  factory.clearRegisteredBehaviorTrees();  // load() builds the only tree
  Tree failing = load(R"(<root BTCPP_format="4"><BehaviorTree ID="U">
    <Sequence><Script code="a := 2"/><Busy name="never" ticks="0" _failureIf="a == 2"/></Sequence>
    </BehaviorTree></root>)");
  EXPECT_EQ(failing.tickOnce(), NodeStatus::FAILURE);
  EXPECT_EQ(counters["never"].starts, 0);
}

TEST_F(BtScriptNodes, WhileHaltsARunningNodeWhenFalse) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="keep := true"/>
      <Busy name="work" ticks="5" _while="keep" _onHalted="halted := 1"/>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  ASSERT_TRUE(tree.rootBlackboard()->set<double>("keep", 0.0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);  // work SKIPPED after the Script's SUCCESS
  EXPECT_EQ(counters["work"].halts, 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("halted").value(), 1);
  // Starting again: keep is set true by the Script, so the node runs.
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(counters["work"].starts, 2);
}

TEST_F(BtScriptNodes, FuzzFindingAFailingHaltScriptThrowsFromHaltTreeButNotFromTheDestructor) {
  // fuzz_tree_xml (21 Dec 2026): a RUNNING node whose _onHalted assigns to a missing entry; the
  // tree's destructor halted it and the RuntimeError ended the program (std::terminate).
  auto xml = [](const std::string& id) {
    return R"(<root BTCPP_format="4" main_tree_to_execute=")" + id + R"("><BehaviorTree ID=")" + id +
           R"("><Busy name="work" ticks="5" _onHalted="missing = 1"/></BehaviorTree></root>)";
  };
  {
    Tree tree = load(xml("A"));
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    EXPECT_THROW(tree.haltTree(), RuntimeError);
    testing::internal::CaptureStderr();
  }
  testing::internal::GetCapturedStderr();
  {
    Tree tree = load(xml("B"));
    EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
    testing::internal::CaptureStderr();
  }  // destroyed while RUNNING: the halt script fails, reported, no throw
  EXPECT_NE(testing::internal::GetCapturedStderr().find("halting the tree on destruction"), std::string::npos);
  Tree moved_into = load(xml("C"));
  EXPECT_EQ(moved_into.tickOnce(), NodeStatus::RUNNING);
  testing::internal::CaptureStderr();
  moved_into = load(xml("D"));  // move-assignment halts the old tree: no throw either
  EXPECT_NE(testing::internal::GetCapturedStderr().find("halting the tree on destruction"), std::string::npos);
}

TEST_F(BtScriptNodes, WhileFalseSkipsAnIdleNode) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Busy name="work" ticks="0" _while="false"/></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SKIPPED);
  EXPECT_EQ(counters["work"].starts, 0);
}

TEST_F(BtScriptNodes, PostConditionsRunOnCompletion) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="ok := 0; ko := 0; post := 0"/>
      <Busy name="a" ticks="1" _onSuccess="ok += 1" _onFailure="ko += 1" _post="post += 1"/>
      <ForceSuccess><Busy name="b" ticks="0" succeed="false" _onSuccess="ok += 10" _onFailure="ko += 10" _post="post += 1"/></ForceSuccess>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::RUNNING);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("post").value(), 0);  // not while RUNNING
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("ok").value(), 1);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("ko").value(), 10);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("post").value(), 2);
}

TEST_F(BtScriptNodes, RuntimeErrorsNameTheNodeAndAttribute) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <AlwaysSuccess name="check" _skipIf="nowhere == 1"/></BehaviorTree></root>)");
  try {
    tree.tickOnce();
    ADD_FAILURE() << "no error";
  } catch (const RuntimeError& e) {
    EXPECT_EQ(std::string(e.what()),
              "T/check: _skipIf: script 'nowhere == 1': variable not found: 'nowhere'");
  }
}

TEST_F(BtScriptNodes, FactoryEnumsReachScriptsAndSwitch) {
  factory.registerScriptingEnum("RED", 0);
  factory.registerScriptingEnum("BLUE", 2);
  EXPECT_THROW(factory.registerScriptingEnum("BLUE", 3), LogicError);
  EXPECT_THROW(factory.registerScriptingEnum("2x", 3), LogicError);
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T">
    <Sequence>
      <Script code="color := BLUE"/>
      <Switch2 variable="{color}" case_1="RED" case_2="BLUE">
        <AlwaysFailure/><Script code="picked := 'blue'"/><AlwaysFailure/>
      </Switch2>
    </Sequence></BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<std::string>("picked").value(), "blue");
}

}  // namespace
}  // namespace sp::bt::test
