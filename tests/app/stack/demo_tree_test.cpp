// The shipped demo tree loads with the stack's registry, and a tree that does not reach
// Actuate is rejected at the first tick (a tree-file error, never a silent skip of physics).
#include <gtest/gtest.h>

#include <fstream>

#include "bt/introspection.h"
#include "bt/tree_nodes_model.h"
#include "app/stack/stack_builder.h"
#include "app/stack/stack_nodes.h"

namespace sp::app {
namespace {

TEST(DemoTree, LoadsWithTheStackRegistryAndDeclaresEveryCustomNode) {
  SimClock clock;
  bt::BehaviorTreeFactory factory(clock);
  register_stack_node_models(factory);
  factory.registerBehaviorTreeFromFile("assets/trees/demo.xml");
  const bt::Tree tree = factory.createMainTree();
  const std::string text = bt::describe(tree);
  for (const char* id : {"SenseVehicle", "RunSpeedNet", "RunLateralNet", "Supervise", "SpeedControl",
                         "LateralControl", "OperatorOverride", "BusHealthy", "CameraHealthy", "Actuate"})
    EXPECT_NE(text.find(id), std::string::npos) << id;
  // The file's TreeNodesModel lists every custom node (what Groot2 needs).
  for (const auto& [id, manifest] : bt::parseTreeNodesModelXML(bt::writeTreeNodesModelXML(factory)))
    EXPECT_TRUE(factory.modelDeclarations().count(id)) << id << " missing from demo.xml's TreeNodesModel";
}

TEST(DemoTree, ATreeThatNeverActuatesIsAnErrorAtTheFirstTick) {
  const char* xml = R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
      <SenseVehicle/><Supervise/></Sequence></BehaviorTree></root>)";
  const std::string path = ::testing::TempDir() + "/no_actuate.xml";
  std::ofstream(path) << xml;
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  StackOptions opt;
  opt.camera = "chase";
  StackConfig cfg;
  cfg.tree_file = path;
  DrivingStack stack(track, sim::SimConfig{}, cfg, make_parts(track, opt));
  EXPECT_THROW(stack.tick(), std::logic_error);
}

}  // namespace
}  // namespace sp::app
