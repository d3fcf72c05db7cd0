// The shipped demo tree: it loads with the loop's registry, a tree that does not reach Actuate
// is an error at the first tick, and each branch of who_drives does what its name says —
// operator_drives (nothing enabled), system_drives (both axes enabled), minimal_risk_stop
// (takeover request, forced deceleration on the longitudinal axis).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "bt/introspection.h"
#include "bt/tree_nodes_model.h"
#include "runtime/control_loop.h"
#include "runtime/loop_nodes.h"
#include "support/fake_vehicle.h"

namespace sp::rt {
namespace {

TEST(DemoTree, LoadsWithTheLoopRegistryAndDeclaresEveryCustomNode) {
  SimClock clock;
  bt::BehaviorTreeFactory factory(clock);
  register_loop_node_models(factory);
  factory.registerBehaviorTreeFromFile("assets/trees/demo.xml");
  const bt::Tree tree = factory.createMainTree();
  const std::string text = bt::describe(tree);
  for (const char* id : {"SenseVehicle", "RunSpeedNet", "RunLateralNet", "Supervise", "SpeedControl",
                         "LateralControl", "SystemEngaged", "MinimalRiskActive", "RequestTakeover",
                         "OperatorDrives", "BusHealthy", "CameraHealthy", "Actuate"})
    EXPECT_NE(text.find(id), std::string::npos) << id;
  // The file's TreeNodesModel lists every custom node (what Groot2 needs).
  for (const auto& [id, manifest] : bt::parseTreeNodesModelXML(bt::writeTreeNodesModelXML(factory)))
    EXPECT_TRUE(factory.modelDeclarations().count(id)) << id << " missing from demo.xml's TreeNodesModel";
}

struct Rig {
  test::FakeVehicle vehicle;
  double curvature = 0.0;
  std::unique_ptr<ControlLoop> loop;
  explicit Rig(const std::string& tree = "assets/trees/demo.xml") {
    LoopConfig c;
    c.tree_file = tree;
    Policies p;
    p.speed = std::make_unique<test::FixedSpeedPolicy>(6.0);
    p.lateral = std::make_unique<test::FixedCurvaturePolicy>(0.0, &curvature);
    loop = std::make_unique<ControlLoop>(c, vehicle, std::move(p));
  }
  void run(int ticks) {
    for (int i = 0; i < ticks; ++i) loop->tick();
  }
  void engage() {
    vehicle.op.engage = true;
    run(10);
    vehicle.op.engage = false;
    run(10);
  }
};

TEST(DemoTree, ATreeThatNeverActuatesIsAnErrorAtTheFirstTick) {
  const std::string path = ::testing::TempDir() + "/no_actuate.xml";
  std::ofstream(path) << R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
      <SenseVehicle/><Supervise/></Sequence></BehaviorTree></root>)";
  Rig rig(path);
  EXPECT_THROW(rig.loop->tick(), std::logic_error);
}

TEST(DemoTree, OperatorDrivesBranchEnablesNoAxisWhileDisengaged) {
  Rig rig;
  rig.run(50);
  EXPECT_EQ(rig.loop->outputs().decision.state, sup::State::kDisengaged);
  EXPECT_NE(rig.loop->active_branch().find("who_drives: operator_drives"), std::string::npos)
      << rig.loop->active_branch();
  EXPECT_FALSE(rig.vehicle.last.accel_enabled);
  EXPECT_FALSE(rig.vehicle.last.steer_enabled);
  EXPECT_FALSE(rig.vehicle.last.takeover_request);
}

TEST(DemoTree, SystemDrivesBranchEnablesBothAxesOnceEngaged) {
  Rig rig;
  rig.run(50);
  rig.engage();
  EXPECT_EQ(rig.loop->outputs().decision.state, sup::State::kEngaged);
  EXPECT_NE(rig.loop->active_branch().find("who_drives: system_drives"), std::string::npos)
      << rig.loop->active_branch();
  EXPECT_TRUE(rig.vehicle.last.accel_enabled);
  EXPECT_TRUE(rig.vehicle.last.steer_enabled);
  EXPECT_FALSE(rig.vehicle.last.takeover_request);
  EXPECT_GT(rig.vehicle.last.command.accel_mps2, 0.0);  // 5 m/s towards the 6 m/s target
}

TEST(DemoTree, MinimalRiskStopBranchRequestsTakeoverAndBrakesOnAFault) {
  Rig rig;
  rig.run(50);
  rig.engage();
  ASSERT_EQ(rig.loop->outputs().decision.state, sup::State::kEngaged);
  rig.curvature = std::numeric_limits<double>::quiet_NaN();  // LateralNet answers NaN: a fault
  rig.run(20);
  EXPECT_EQ(rig.loop->outputs().decision.state, sup::State::kSoftDisabling);
  EXPECT_NE(rig.loop->active_branch().find("who_drives: minimal_risk_stop"), std::string::npos)
      << rig.loop->active_branch();
  EXPECT_TRUE(rig.vehicle.last.takeover_request);
  EXPECT_TRUE(rig.vehicle.last.accel_enabled);
  rig.run(400);  // past the takeover countdown: the minimal-risk stop brakes
  EXPECT_EQ(rig.loop->outputs().decision.state, sup::State::kMinimalRiskStop);
  EXPECT_TRUE(rig.vehicle.last.takeover_request);
  EXPECT_LT(rig.vehicle.last.command.accel_mps2, -0.5);
}

}  // namespace
}  // namespace sp::rt
