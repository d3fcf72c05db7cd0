// TreeXmlWriter and the SubTree models (bt/tree_xml_writer.h): load, write, load, compare, on a
// tree saved from the output of writeTreeNodesModelXML (what `speedpilot tree model` prints) and
// on assets/trees/demo.xml.
#include <fstream>
#include <regex>
#include <sstream>

#include "bt/tree_xml_writer.h"
#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Registers a no-op node for every declaration of a TreeNodesModel (as Groot2 shows them).
void registerModelNodes(BehaviorTreeFactory& factory, const std::string& xml) {
  for (const auto& [id, declared] : parseTreeNodesModelXML(xml)) {
    if (declared.type == NodeType::SubTree || factory.manifest(id) != nullptr) continue;
    TreeNodeManifest manifest = declared;
    if (manifest.type == NodeType::Condition) {
      factory.registerSimpleCondition(id, [](TreeNode&) { return NodeStatus::SUCCESS; }, manifest.ports);
    } else {
      factory.registerSimpleAction(id, [](TreeNode&) { return NodeStatus::SUCCESS; }, manifest.ports);
    }
  }
}

/// describe() without the XML lines (the written document has its own line numbers).
std::string structure(const Tree& tree) {
  return std::regex_replace(describe(tree), std::regex(", line [0-9]+"), "");
}

/// load(text) -> write -> load -> write: both writes equal, both trees describe() the same.
void expectRoundTrip(const std::string& text, const std::function<void(BehaviorTreeFactory&)>& setup) {
  SimClock clock;
  BehaviorTreeFactory first(clock);
  setup(first);
  first.registerBehaviorTreeFromText(text);
  const std::string written = writeTreeXML(first);

  BehaviorTreeFactory second(clock);
  setup(second);
  second.registerBehaviorTreeFromText(written);
  EXPECT_EQ(writeTreeXML(second), written);
  EXPECT_EQ(second.registeredBehaviorTrees(), first.registeredBehaviorTrees());
  const std::string original = structure(first.createMainTree());
  EXPECT_FALSE(original.empty());
  EXPECT_EQ(structure(second.createMainTree()), original);
}

TEST(BtXmlWriter, TreeSavedFromTheNodesModelRoundTrips) {
  SimClock clock;
  std::map<std::string, ActionCounters> counters;
  const auto setup = [&counters](BehaviorTreeFactory& f) {
    f.registerNodeType<CountingAction>("Busy", &counters);
  };
  BehaviorTreeFactory models(clock);
  setup(models);
  std::string text = writeTreeNodesModelXML(models, true);  // what `tree model` prints
  const std::string trees = R"(
  <BehaviorTree ID="Main">
    <Sequence name="top">
      <Busy name="work" ticks="2" _skipIf="skip == 1"/>
      <SubTree ID="Worker" count="{n}" label="fixed"/>
      <Script code="done := true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Worker">
    <Sequence><Script code="count := 3"/><Busy ticks="{count}" succeed="true"/></Sequence>
  </BehaviorTree>
)";
  text.insert(text.find("<TreeNodesModel>"), trees);
  text.replace(text.find("<root BTCPP_format=\"4\">"), 23, R"(<root BTCPP_format="4" main_tree_to_execute="Main">)");
  expectRoundTrip(text, setup);

  BehaviorTreeFactory loaded(clock);
  setup(loaded);
  loaded.registerBehaviorTreeFromText(text);
  const std::map<std::string, TreeNodeManifest> subtrees = subtreeModels(loaded);
  ASSERT_EQ(subtrees.count("Worker"), 1u);
  const PortsList& ports = subtrees.at("Worker").ports;
  ASSERT_EQ(ports.size(), 2u);
  EXPECT_EQ(ports.at("count").direction, PortDirection::INPUT);  // read by Busy's ticks
  EXPECT_EQ(ports.at("label").direction, PortDirection::INPUT);  // not used inside
  const std::string model = writeTreeNodesModelXML(loaded, false, true);
  EXPECT_NE(model.find("<SubTree ID=\"Worker\">"), std::string::npos) << model;
  EXPECT_NE(model.find("<input_port name=\"count\"/>"), std::string::npos) << model;
}

TEST(BtXmlWriter, SubTreeModelDirectionsFollowTheBody) {
  SimClock clock;
  BehaviorTreeFactory factory(clock);
  factory.registerSimpleAction("Produce", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {OutputPort<double>("out", "")});
  factory.registerSimpleAction("Consume", [](TreeNode&) { return NodeStatus::SUCCESS; },
                               {InputPort<double>("in", "")});
  factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4" main_tree_to_execute="M">
    <BehaviorTree ID="M"><SubTree ID="S" produced="{a}" both="{b}" consumed="{c}"/></BehaviorTree>
    <BehaviorTree ID="S"><Sequence>
      <Produce out="{produced}"/><Produce out="{both}"/><Consume in="{both}"/><Consume in="{consumed}"/>
    </Sequence></BehaviorTree></root>)");
  const PortsList ports = subtreeModels(factory).at("S").ports;
  EXPECT_EQ(ports.at("produced").direction, PortDirection::OUTPUT);
  EXPECT_EQ(ports.at("both").direction, PortDirection::INOUT);
  EXPECT_EQ(ports.at("consumed").direction, PortDirection::INPUT);
}

TEST(BtXmlWriter, DemoTreeRoundTrips) {
  const std::string demo = readFile("assets/trees/demo.xml");
  ASSERT_FALSE(demo.empty());
  expectRoundTrip(demo, [&demo](BehaviorTreeFactory& f) { registerModelNodes(f, demo); });
}

TEST(BtXmlWriter, UnnamedTreeIsWrittenWithItsRegisteredId) {
  SimClock clock;
  BehaviorTreeFactory factory(clock);
  factory.registerBehaviorTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_NE(writeTreeXML(factory).find("<BehaviorTree ID=\"BehaviorTree_0\">"), std::string::npos);
}

}  // namespace
}  // namespace sp::bt::test
