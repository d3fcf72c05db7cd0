// Load errors carry the XML line and node path (cf. BT.CPP tests/gtest_factory.cpp).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtFactoryErrors = BtFixture;

/// Loads `xml` and returns the LoadError it must raise.
LoadError loadError(BehaviorTreeFactory& factory, const std::string& xml) {
  try {
    factory.registerBehaviorTreeFromText(xml);
    static_cast<void>(factory.createMainTree());
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError for:\n" << xml;
  return LoadError("", 0, "", "");
}

void expectError(const LoadError& e, int line, const std::string& path, const std::string& text) {
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.nodePath(), path) << e.what();
  EXPECT_NE(e.reason().find(text), std::string::npos) << e.what();
}

TEST_F(BtFactoryErrors, UnknownNode) {
  expectError(loadError(factory, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Sequence name="root">
      <FlyToTheMoon/>
    </Sequence>
  </BehaviorTree>
</root>)"),
              4, "MainTree/root/FlyToTheMoon", "unknown node 'FlyToTheMoon'");
}

TEST_F(BtFactoryErrors, UnknownPortListsTheDeclaredOnes) {
  expectError(loadError(factory, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Sleep name="nap"
           milliseconds="10"/>
  </BehaviorTree>
</root>)"),
              4, "MainTree/nap", "unknown port 'milliseconds' for node 'Sleep' (declared ports: msec)");
}

TEST_F(BtFactoryErrors, ScriptErrorsNameTheAttributeAndLine) {
  for (const char* attribute : {"_skipIf", "_successIf", "_failureIf", "_while", "_onSuccess",
                                "_onFailure", "_onHalted", "_post"}) {
    BehaviorTreeFactory fresh(clock);
    const std::string xml = std::string(R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <AlwaysSuccess )") + attribute + R"(="x == == 1"/>
  </BehaviorTree>
</root>)";
    expectError(loadError(fresh, xml), 3, "MainTree/AlwaysSuccess",
                std::string(attribute) + ": script error at position 5: expected an operand (got '==')");
  }
  expectError(loadError(factory, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><Script code="x:=(1"/></BehaviorTree></root>)"),
              2, "MainTree/Script", "port 'code': script error at position 5: expected ')' (got end of script)");
  BehaviorTreeFactory second(clock);
  expectError(loadError(second, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><AlwaysSuccess _skipWhen="x"/></BehaviorTree></root>)"),
              2, "MainTree/AlwaysSuccess", "unknown special attribute '_skipWhen'");
}

TEST_F(BtFactoryErrors, ChildCounts) {
  expectError(loadError(factory, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree">
    <Inverter name="inv"><AlwaysSuccess/><AlwaysFailure/></Inverter>
  </BehaviorTree></root>)"),
              3, "MainTree/inv", "'Inverter' (Decorator) needs 1 children, has 2");
  BehaviorTreeFactory second(clock);
  expectError(loadError(second, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><Sequence/></BehaviorTree></root>)"),
              2, "MainTree/Sequence", "needs at least 1 children, has 0");
  BehaviorTreeFactory third(clock);
  expectError(loadError(third, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><IfThenElse><AlwaysSuccess/></IfThenElse></BehaviorTree></root>)"),
              2, "MainTree/IfThenElse", "needs 2 to 3 children, has 1");
  BehaviorTreeFactory fourth(clock);
  expectError(loadError(fourth, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><AlwaysSuccess><AlwaysSuccess/></AlwaysSuccess></BehaviorTree></root>)"),
              2, "MainTree/AlwaysSuccess", "needs 0 children, has 1");
}

TEST_F(BtFactoryErrors, FormatVersion) {
  expectError(loadError(factory, R"(<root BTCPP_format="3"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>)"),
              1, "", "BTCPP_format=\"3\" is not supported");
  // A <root> without BTCPP_format is read as format 4 with a warning, as BT.CPP v4 does.
  BehaviorTreeFactory fresh(clock);
  fresh.registerBehaviorTreeFromText(R"(<root><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree></root>)");
  ASSERT_EQ(fresh.warnings().size(), 1u);
  EXPECT_EQ(fresh.warnings()[0], "<text>:1: <root> has no BTCPP_format attribute: read as BTCPP_format=\"4\"");
  EXPECT_EQ(fresh.createMainTree().tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtFactoryErrors, MalformedXmlReportsTinyxmlLine) {
  const LoadError e = loadError(factory, "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"T\">\n"
                                         "    <Sequence>\n  </BehaviorTree>\n</root>");
  EXPECT_EQ(e.line(), 3) << e.what();  // tinyxml2 names the element left open
  EXPECT_NE(e.reason().find("malformed XML"), std::string::npos);
}

TEST_F(BtFactoryErrors, BadLiteralAndLiteralOutput) {
  expectError(loadError(factory, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><Timeout msec="soon"><AlwaysSuccess/></Timeout></BehaviorTree></root>)"),
              2, "MainTree/Timeout", "port 'msec': cannot convert \"soon\" to unsigned int");
  factory.registerSimpleAction("Produce", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {OutputPort<int>("value", "")});
  BehaviorTreeFactory& f = factory;
  f.clearRegisteredBehaviorTrees();
  expectError(loadError(f, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><Produce value="3"/></BehaviorTree></root>)"),
              2, "MainTree/Produce", "output port 'value' must name a blackboard entry");
}

TEST_F(BtFactoryErrors, ExplicitFormMustMatchTheRegisteredType) {
  expectError(loadError(factory, R"(<root BTCPP_format="4">
  <BehaviorTree ID="MainTree"><Condition ID="Busy"/></BehaviorTree></root>)"),
              2, "MainTree/Busy", "'Busy' is registered with type Action");
}

TEST_F(BtFactoryErrors, ExplicitAndCompactFormsBuildTheSameTree) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Control ID="Sequence" name="seq">
        <Condition ID="Flag" flag="on"/>
        <Decorator ID="Inverter"><Action ID="AlwaysFailure"/></Decorator>
      </Control>
    </BehaviorTree></root>)");
  flags["on"] = true;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootNode()->registrationName(), "Sequence");
}

TEST_F(BtFactoryErrors, DuplicateTreeAndMainTreeSelection) {
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Two">
    <BehaviorTree ID="One"><AlwaysFailure/></BehaviorTree>
    <BehaviorTree ID="Two"><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(factory.createMainTree().tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(factory.createTree("One").tickOnce(), NodeStatus::FAILURE);
  expectError(loadError(factory, R"(<root BTCPP_format="4">
    <BehaviorTree ID="One"><AlwaysFailure/></BehaviorTree></root>)"),
              2, "One", "already registered");
}

TEST_F(BtFactoryErrors, RegistrationMistakesAreLogicErrors) {
  EXPECT_THROW(factory.registerSimpleAction("Sequence", [](TreeNode&) { return NodeStatus::SUCCESS; }),
               LogicError);
  EXPECT_THROW(factory.registerSimpleAction("SubTree", [](TreeNode&) { return NodeStatus::SUCCESS; }),
               LogicError);
  factory.registerSimpleAction("Bad", [](TreeNode&) { return NodeStatus::RUNNING; });
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Bad/></BehaviorTree></root>)");
  EXPECT_THROW(tree.tickOnce(), LogicError);  // a synchronous action may not return RUNNING
}

TEST_F(BtFactoryErrors, FromFileNamesTheFile) {
  try {
    factory.registerBehaviorTreeFromFile("tests/bt/does_not_exist.xml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "tests/bt/does_not_exist.xml");
  }
}

}  // namespace
}  // namespace sp::bt::test
