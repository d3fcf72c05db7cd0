// Typed ports and the blackboard (cf. BT.CPP tests/gtest_ports.cpp, gtest_blackboard.cpp).
#include <cmath>
#include <sstream>

#include "bt_test_support.h"

namespace sp::bt::test {
struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};
}  // namespace sp::bt::test

// A user type read from "x;y" literals, as BT.CPP users write convertFromString<Position2D>.
template <>
sp::bt::test::Point2 sp::bt::convertFromString<sp::bt::test::Point2>(std::string_view text) {
  const auto split = text.find(';');
  if (split == std::string_view::npos) throw RuntimeError("expected \"x;y\", got " + std::string(text));
  return {convertFromString<double>(text.substr(0, split)),
          convertFromString<double>(text.substr(split + 1))};
}

namespace sp::bt::test {
namespace {

class BtPorts : public BtFixture {
 protected:
  BtPorts() {
    factory.registerSimpleAction(
        "Read",
        [this](TreeNode& node) {
          const Expected<int> count = node.getInput<int>("count");
          const Expected<double> gain = node.getInput<double>("gain");
          const Expected<bool> enabled = node.getInput<bool>("enabled");
          const Expected<std::string> label = node.getInput<std::string>("label");
          const Expected<Point2> goal = node.getInput<Point2>("goal");
          errors.clear();
          for (const std::string* e :
               {count ? nullptr : &count.error(), gain ? nullptr : &gain.error(),
                enabled ? nullptr : &enabled.error(), label ? nullptr : &label.error(),
                goal ? nullptr : &goal.error()}) {
            if (e != nullptr) errors.push_back(*e);
          }
          if (!errors.empty()) return NodeStatus::FAILURE;
          read_count = *count;
          read_gain = *gain;
          read_enabled = *enabled;
          read_label = *label;
          read_goal = *goal;
          return NodeStatus::SUCCESS;
        },
        {InputPort<int>("count", 7, "an int with a default"), InputPort<double>("gain", ""),
         InputPort<bool>("enabled", false, ""), InputPort<std::string>("label", "none", ""),
         InputPort<Point2>("goal", "a user type")});
    factory.registerSimpleAction(
        "Write",
        [](TreeNode& node) {
          const Result a = node.setOutput("result", 42);
          const Result b = node.setOutput("goal", Point2{1.5, -2.0});
          return a && b ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
        },
        {OutputPort<int>("result", ""), OutputPort<Point2>("goal", "")});
  }

  std::vector<std::string> errors;
  int read_count = 0;
  double read_gain = 0.0;
  bool read_enabled = false;
  std::string read_label;
  Point2 read_goal;
};

TEST_F(BtPorts, LiteralsDefaultsAndUserTypes) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Read gain="0.25" enabled="true" goal="3.0;4.5"/>
    </BehaviorTree></root>)");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS) << ::testing::PrintToString(errors);
  EXPECT_EQ(read_count, 7);
  EXPECT_DOUBLE_EQ(read_gain, 0.25);
  EXPECT_TRUE(read_enabled);
  EXPECT_EQ(read_label, "none");
  EXPECT_DOUBLE_EQ(read_goal.x_m, 3.0);
  EXPECT_DOUBLE_EQ(read_goal.y_m, 4.5);
}

TEST_F(BtPorts, OutputsFeedInputsThroughTheBlackboard) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Sequence>
        <Write result="{answer}" goal="{target}"/>
        <Read count="{answer}" gain="{gain}" goal="{target}" label="{=}"/>
      </Sequence>
    </BehaviorTree></root>)");
  ASSERT_TRUE(tree.rootBlackboard()->set("gain", 0.5));
  ASSERT_TRUE(tree.rootBlackboard()->set("label", std::string("from board")));
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS) << ::testing::PrintToString(errors);
  EXPECT_EQ(read_count, 42);
  EXPECT_DOUBLE_EQ(read_goal.x_m, 1.5);
  EXPECT_EQ(read_label, "from board");
  EXPECT_EQ(tree.rootBlackboard()->get<int>("answer").value(), 42);
}

TEST_F(BtPorts, MissingEntryIsAnErrorValueNamingTheKey) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Read gain="{nowhere}" goal="0;0"/>
    </BehaviorTree></root>)");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::FAILURE);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("'nowhere' not found"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("gain"), std::string::npos) << errors[0];
}

TEST_F(BtPorts, BlackboardTypesAreLockedAndTextConverts) {
  auto board = Blackboard::create();
  ASSERT_TRUE(board->set("speed", 12.5));
  EXPECT_FALSE(board->set("speed", 3));  // int into a double entry
  ASSERT_TRUE(board->set("speed", std::string("13.5")));
  EXPECT_DOUBLE_EQ(board->get<double>("speed").value(), 13.5);
  ASSERT_TRUE(board->set("mode", "42"));
  EXPECT_EQ(board->get<int>("mode").value(), 42);
  EXPECT_FALSE(board->get<int>("speed"));
  EXPECT_EQ(board->getAsText("speed").value(), "13.5");
}

TEST_F(BtPorts, SetBlackboardWritesLiteralsAndCopiesEntries) {
  Tree tree = load(R"(
    <root BTCPP_format="4"><BehaviorTree ID="MainTree">
      <Sequence>
        <SetBlackboard value="17" output_key="count"/>
        <Write result="{typed}" goal="{goal}"/>
        <SetBlackboard value="{typed}" output_key="{copy}"/>
        <Read count="{count}" gain="1" goal="{goal}"/>
      </Sequence>
    </BehaviorTree></root>)");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS) << ::testing::PrintToString(errors);
  EXPECT_EQ(read_count, 17);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("copy").value(), 42);
}

TEST_F(BtPorts, RootBlackboardReferenceFromASubtree) {
  Tree tree = load(R"(
    <root BTCPP_format="4" main_tree_to_execute="MainTree">
      <BehaviorTree ID="MainTree"><SubTree ID="Inner"/></BehaviorTree>
      <BehaviorTree ID="Inner"><Write result="{@global}" goal="{local}"/></BehaviorTree>
    </root>)");
  ASSERT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.rootBlackboard()->get<int>("global").value(), 42);
  EXPECT_FALSE(tree.rootBlackboard()->contains("local"));
}

TEST(BtConversion, BuiltinConversions) {
  EXPECT_EQ(convertFromString<int>("-12"), -12);
  EXPECT_EQ(convertFromString<unsigned>("+5"), 5u);
  EXPECT_THROW(convertFromString<unsigned>("-5"), RuntimeError);
  EXPECT_THROW(convertFromString<int>("12abc"), RuntimeError);
  EXPECT_DOUBLE_EQ(convertFromString<double>(" 1e-3 "), 1e-3);
  EXPECT_TRUE(convertFromString<bool>("true"));
  EXPECT_FALSE(convertFromString<bool>("0"));
  EXPECT_THROW(convertFromString<bool>("yes"), RuntimeError);
  EXPECT_EQ(toStr(0.1), "0.1");
  EXPECT_EQ(toStr(true), "true");
}

}  // namespace
}  // namespace sp::bt::test
