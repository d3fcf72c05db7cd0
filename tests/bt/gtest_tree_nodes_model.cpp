// TreeNodesModel written for Groot2 and read back (cf. BT.CPP writeTreeNodesModelXML).
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

using BtTreeNodesModel = BtFixture;

TEST_F(BtTreeNodesModel, WritesCustomNodesWithTheirPorts) {
  const std::string xml = writeTreeNodesModelXML(factory);
  EXPECT_NE(xml.find(R"(<root BTCPP_format="4">)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Action ID="Busy">)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<input_port name="ticks" type="int" default="1">RUNNING ticks before completing</input_port>)"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find(R"(<Condition ID="Flag">)"), std::string::npos) << xml;
  EXPECT_EQ(xml.find(R"(ID="Sequence")"), std::string::npos) << "built-ins are left out";
  EXPECT_NE(writeTreeNodesModelXML(factory, true).find(R"(<Control ID="Sequence"/>)"),
            std::string::npos);
}

TEST_F(BtTreeNodesModel, RoundTripsThroughTheParser) {
  factory.registerSimpleAction("Drive", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {InputPort<double>("speed_mps", 10.0, "target speed"),
                                OutputPort<int>("laps", "laps done"),
                                BidirectionalPort<std::string>("mode", "")});
  const auto parsed = parseTreeNodesModelXML(writeTreeNodesModelXML(factory));
  ASSERT_EQ(parsed.size(), 3u);
  const TreeNodeManifest& drive = parsed.at("Drive");
  EXPECT_EQ(drive.type, NodeType::Action);
  ASSERT_EQ(drive.ports.size(), 3u);
  EXPECT_EQ(drive.ports.at("speed_mps").direction, PortDirection::INPUT);
  EXPECT_EQ(drive.ports.at("speed_mps").type_name, "double");
  EXPECT_EQ(drive.ports.at("speed_mps").default_value.value(), "10");
  EXPECT_EQ(drive.ports.at("speed_mps").description, "target speed");
  EXPECT_EQ(drive.ports.at("laps").direction, PortDirection::OUTPUT);
  EXPECT_EQ(drive.ports.at("mode").direction, PortDirection::INOUT);
  EXPECT_EQ(drive.ports.at("mode").type_name, "std::string");
}

TEST_F(BtTreeNodesModel, ModelInATreeFileIsReadAndChecked) {
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
    <BehaviorTree ID="MainTree"><Busy ticks="2"/></BehaviorTree>
    <TreeNodesModel>
      <Action ID="Busy"><input_port name="ticks" type="int" default="1"/></Action>
      <Action ID="NotRegisteredHere"><input_port name="p"/></Action>
    </TreeNodesModel>
  </root>)");
  EXPECT_EQ(factory.modelDeclarations().size(), 2u);
  EXPECT_EQ(factory.modelDeclarations().at("NotRegisteredHere").ports.count("p"), 1u);

  BehaviorTreeFactory stale(clock);
  stale.registerNodeType<CountingAction>("Busy", &counters);
  try {
    stale.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
    <TreeNodesModel>
      <Condition ID="Busy"/>
    </TreeNodesModel>
  </root>)");
    FAIL() << "a model that disagrees with the registry is a load error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.reason().find("declared as Condition but registered as Action"), std::string::npos);
  }
  try {
    stale.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
    <TreeNodesModel><Action ID="Busy"><input_port name="tics"/></Action></TreeNodesModel>
  </root>)");
    FAIL() << "a model port the node does not provide is a load error";
  } catch (const LoadError& e) {
    EXPECT_NE(e.reason().find("declares port 'tics'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sp::bt::test
