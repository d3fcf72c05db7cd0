// Operator in closed loop: engage by script, a brake tap disengages within one tick, gas
// overrides the longitudinal axis only; script parse errors name the line.
#include <gtest/gtest.h>

#include "runtime/sim/operator_script.h"
#include "runtime/sim/sim_run.h"

namespace sp::rt {
namespace {

struct Fixture {
  sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  std::unique_ptr<SimRun> stack;
  Fixture() {
    SimRunOptions opt;
    opt.camera = "chase";
    stack = std::make_unique<SimRun>(track, opt);
  }
  void run_until(double t_s, OperatorScript& script) {
    while (stack->session().clock().now_s() < t_s - 1e-9) {
      for (const ScriptEvent& e : script.due(stack->session().clock().now_s())) stack->op().key(e.key, e.edge);
      stack->tick();
    }
  }
};

TEST(Operator, BrakeTapDisengagesOnTheSameTickInClosedLoop) {
  Fixture f;
  OperatorScript script = OperatorScript::parse("1.0 e\n8.0 b\n", "test");
  f.run_until(8.0, script);
  ASSERT_EQ(f.stack->loop().outputs().decision.state, sup::State::kEngaged);
  ASSERT_GT(f.stack->loop().inputs().supervisor.vehicle.speed_mps, 2.0);
  f.run_until(8.01, script);  // the tick at t = 8.0 carries the brake
  EXPECT_TRUE(f.stack->loop().inputs().supervisor.op.brake_pressed);
  EXPECT_EQ(f.stack->loop().outputs().decision.state, sup::State::kDisengaged);
  EXPECT_FALSE(f.stack->loop().outputs().decision.longitudinal_active);
  // The operator's own brake is what actuation applies.
  EXPECT_LT(f.stack->car().executed().accel_mps2, -1.0);
}

TEST(Operator, GasOverridesLongitudinalOnlyWhileHeld) {
  Fixture f;
  OperatorScript script = OperatorScript::parse("1.0 e\n6.0 g down\n7.0 g up\n", "test");
  f.run_until(6.5, script);
  const auto& d = f.stack->loop().outputs().decision;
  EXPECT_EQ(d.state, sup::State::kOverriding);
  EXPECT_FALSE(d.longitudinal_active);
  EXPECT_TRUE(d.lateral_active);
  f.run_until(7.5, script);
  EXPECT_EQ(f.stack->loop().outputs().decision.state, sup::State::kEngaged);
}

TEST(OperatorScript, ParsesTapsAndEdgesAndRejectsBadLinesWithTheirNumber) {
  OperatorScript s = OperatorScript::parse("# demo\n1.0 e\n\n2.5 g down  # hold\n3 g up\n", "s.txt");
  ASSERT_EQ(s.events().size(), 3u);
  EXPECT_EQ(s.events()[1].edge, KeyEdge::kDown);
  EXPECT_EQ(s.events()[1].line, 4);
  EXPECT_EQ(s.due(2.5).size(), 2u);
  EXPECT_EQ(s.due(2.9).size(), 0u);
  auto message = [](const char* text) {
    try {
      OperatorScript::parse(text, "s.txt");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("1.0 e\n0.5 b\n").rfind("s.txt:2: times must not decrease", 0), 0u);
  EXPECT_EQ(message("1.0 x\n").rfind("s.txt:1: unknown key 'x'", 0), 0u);
  EXPECT_EQ(message("abc e\n").rfind("s.txt:1: bad time", 0), 0u);
  EXPECT_EQ(message("1.0 g sideways\n").rfind("s.txt:1: unknown edge", 0), 0u);
}

}  // namespace
}  // namespace sp::rt
