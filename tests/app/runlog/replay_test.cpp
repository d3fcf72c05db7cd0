// Record a short closed-loop run (engage, drive, brake), replay it: identical. Perturb one
// logged output: replay reports that tick and field.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/runlog/replay.h"
#include "runtime/sim/operator_script.h"
#include "runtime/sim/sim_run.h"

namespace sp::runlog {
namespace {

std::string record_log() {
  // One file per test: ctest runs the cases of this file as parallel processes.
  const std::string path = ::testing::TempDir() + "/replay_test_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".jsonl";
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  rt::SimRunOptions opt;
  opt.camera = "chase";
  rt::SimRun stack(track, opt);
  RunLogWriter writer(path);
  stack.loop().set_observer([&](const rt::TickRecord& r) { writer.write(r); });
  rt::OperatorScript script = rt::OperatorScript::parse("1.0 e\n9.0 b\n", "test");
  while (stack.session().clock().now_s() < 10.0) {
    for (const auto& e : script.due(stack.session().clock().now_s())) stack.op().key(e.key, e.edge);
    stack.tick();
  }
  return path;
}

TEST(Replay, AClosedLoopRunReplaysIdentically) {
  const RunLog log = read_run_log(record_log());
  ASSERT_EQ(log.ticks.size(), 1000u);
  const ReplayReport r = replay(log, rt::LoopConfig{});
  EXPECT_EQ(r.ticks, 1000u);
  EXPECT_EQ(r.differing_ticks, 0u) << (r.first.empty() ? "" : r.first[0].field);
}

TEST(Replay, APerturbedOutputIsReportedWithItsTickAndField) {
  const std::string path = record_log();
  std::ifstream in(path);
  std::stringstream out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 502) {  // tick 500: change the logged gated acceleration
      const auto at = line.find("\"gated\":[");
      ASSERT_NE(at, std::string::npos);
      const auto end = line.find(',', at + 9);
      line.replace(at + 9, end - (at + 9), "0.123");
    }
    out << line << "\n";
  }
  const std::string bad = ::testing::TempDir() + "/replay_test_bad.jsonl";
  std::ofstream(bad) << out.str();
  const ReplayReport r = replay(read_run_log(bad), rt::LoopConfig{});
  ASSERT_EQ(r.differing_ticks, 1u);
  EXPECT_EQ(r.first[0].tick, 500u);
  EXPECT_EQ(r.first[0].field, "gated.accel_mps2");
  EXPECT_EQ(r.first[0].logged, "0.123");
}

TEST(RunLog, NonFiniteValuesRoundTripAndBadLinesNameTheirLine) {
  rt::TickInputs in;
  in.supervisor.obstacle_distance_m = std::numeric_limits<double>::infinity();
  in.supervisor.nets.target_speed_mps = std::numeric_limits<double>::quiet_NaN();
  const LoggedTick t = tick_from_line(tick_to_line(in, rt::TickOutputs{}), "x", 2);
  EXPECT_TRUE(std::isinf(t.inputs.supervisor.obstacle_distance_m));
  EXPECT_TRUE(std::isnan(t.inputs.supervisor.nets.target_speed_mps));
  try {
    tick_from_line("{\"tick\": 1}", "log.jsonl", 7);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("log.jsonl:7: ", 0), 0u);
  }
}

}  // namespace
}  // namespace sp::runlog
