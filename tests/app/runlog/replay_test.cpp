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

/// A lateral network biased by +0.03 1/m from t = 8 s: the lane-tracking check hands the wheel
/// to the fallback, then the takeover request and the minimal-risk stop follow.
class BiasedLateral final : public rt::LateralPolicy {
 public:
  explicit BiasedLateral(std::unique_ptr<rt::LateralPolicy> base) : base_(std::move(base)) {}
  double curvature_1pm(const cv::Mat& frame, const rt::PolicyContext& ctx) override {
    return base_->curvature_1pm(frame, ctx) + (ctx.t_s >= 8.0 ? 0.03 : 0.0);
  }
  void reset() override { base_->reset(); }
  [[nodiscard]] const char* name() const override { return "biased"; }

 private:
  std::unique_ptr<rt::LateralPolicy> base_;
};

TEST(Replay, ARunWhereTheGuardTookTheWheelReplaysIdentically) {
  const std::string path = ::testing::TempDir() + "/replay_test_guard.jsonl";
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  rt::SimRunOptions opt;
  opt.camera = "chase";
  opt.car.op.engage_at_s = 1.0;
  opt.car.report_objects = true;
  opt.wrap_lateral = [](std::unique_ptr<rt::LateralPolicy> base, const sim::SimSession&) {
    return std::unique_ptr<rt::LateralPolicy>(std::make_unique<BiasedLateral>(std::move(base)));
  };
  {
    rt::SimRun stack(track, opt);
    RunLogWriter writer(path);
    stack.loop().set_observer([&](const rt::TickRecord& r) { writer.write(r); });
    while (stack.session().clock().now_s() < 30.0) stack.tick();
  }
  const RunLog log = read_run_log(path);
  bool handed_over = false;
  for (const LoggedTick& t : log.ticks)
    for (const sup::Event& e : t.outputs.decision.events)
      handed_over |= e.kind == sup::EventKind::kLateralSourceChanged && e.detail.find("->fallback") != std::string::npos;
  ASSERT_TRUE(handed_over) << "the biased network must have lost the wheel (else this tests nothing)";
  EXPECT_TRUE(log.ticks.back().inputs.supervisor.corridor.valid);
  const ReplayReport r = replay(log, rt::LoopConfig{});
  EXPECT_EQ(r.differing_ticks, 0u) << (r.first.empty() ? "" : r.first[0].field + " at tick " + std::to_string(r.first[0].tick));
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
