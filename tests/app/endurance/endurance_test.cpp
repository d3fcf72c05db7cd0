// Endurance laps are episodes: the run sharded 1/2 + 2/2 (and 1/3 + 2/3 + 3/3) and merged is the
// unsharded run, byte for byte in its JSON; the JSON round-trips; a merge of shards that do not
// make one run, a malformed summary and a bad --shard are refused naming why; the jerk
// percentile of merged histograms is that of all samples; a stop the expert would not make is
// counted and the expert's own are not; a run log of several episodes replays.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/endurance/endurance.h"
#include "app/runlog/replay.h"
#include "runtime/policy.h"
#include "nets/dataset/types.h"

#include <nlohmann/json.hpp>

namespace sp::app {
namespace {

const sim::Track& replica() {
  static const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  return track;
}

EnduranceOptions oracle_run(int laps, std::uint64_t seed, EnduranceShard shard = {}) {
  EnduranceOptions opt;
  opt.laps = laps;
  opt.shard = shard;
  opt.run.seed = seed;
  opt.run.camera = "chase";  // the oracle needs no pixels
  opt.run.car.op = rt::safety_driver_operator();
  return opt;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/endurance_test_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
  std::ofstream(path) << text;
  return path;
}

EnduranceResult through_file(const EnduranceResult& r, const std::string& name) {
  const std::vector<EnduranceResult> back = read_endurance_json(temp_file(name, endurance_json(r)));
  EXPECT_EQ(back.size(), 1u);
  return back.front();
}

TEST(Endurance, ShardsMergeIntoExactlyTheUnshardedRun) {
  const EnduranceResult whole = run_endurance(replica(), oracle_run(3, 7));
  ASSERT_EQ(whole.laps.size(), 3u);
  EXPECT_EQ(whole.run.laps_failed(), 0);
  EXPECT_GT(whole.engaged_fraction, 0.9);
  const std::string expected = endurance_json(whole);
  for (int n : {2, 3}) {
    std::vector<EnduranceResult> shards;
    std::vector<std::string> names;
    for (int i = n; i >= 1; --i) {  // any order
      const EnduranceResult s = run_endurance(replica(), oracle_run(3, 7, {i, n}));
      EXPECT_EQ(static_cast<int>(s.laps.size()), (3 - i) / n + 1);
      names.push_back(std::to_string(i) + "of" + std::to_string(n) + ".json");
      shards.push_back(through_file(s, names.back()));
    }
    const EnduranceResult merged = merge_endurance(shards, names);
    EXPECT_EQ(endurance_json(merged), expected) << n << " shards";
    EXPECT_EQ(endurance_table(merged), endurance_table(whole));
  }
}

TEST(Endurance, TheSummaryRoundTripsEveryFigure) {
  const EnduranceResult r = run_endurance(replica(), oracle_run(2, 3));
  const EnduranceResult back = through_file(r, "r.json");
  EXPECT_EQ(endurance_json(back), endurance_json(r));
  EXPECT_EQ(back.jerk_p99_mps3, r.jerk_p99_mps3);
  EXPECT_EQ(back.engaged_fraction, r.engaged_fraction);
  EXPECT_EQ(back.laps[1].record.time_s(), r.laps[1].record.time_s());
}

TEST(Endurance, AMergeOfShardsThatAreNotOneRunIsRefused) {
  const EnduranceResult a = run_endurance(replica(), oracle_run(2, 5, {1, 2}));
  const EnduranceResult b = run_endurance(replica(), oracle_run(2, 5, {2, 2}));
  const EnduranceResult other_seed = run_endurance(replica(), oracle_run(2, 6, {2, 2}));
  const auto refused = [](const std::vector<EnduranceResult>& s, const std::string& needle) {
    try {
      (void)merge_endurance(s, {"a.json", "b.json"});
      ADD_FAILURE() << "accepted; expected: " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused({a}, "lap 2 of 2 is in none");
  refused({a, a}, "lap 1 is in both a.json and b.json");
  refused({a, other_seed}, "b.json is another run: seed 6");
  EXPECT_NO_THROW((void)merge_endurance({a, b}, {"a.json", "b.json"}));
}

TEST(Endurance, AMalformedSummaryIsRefusedWithFileLineAndField) {
  const EnduranceResult r = run_endurance(replica(), oracle_run(1, 2));
  std::string text = endurance_json(r);
  const auto refused = [&](const std::string& from, const std::string& to, const std::string& needle) {
    std::string bad = text;
    const auto at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    const std::string path = temp_file("bad.json", bad);
    try {
      (void)read_endurance_json(path);
      ADD_FAILURE() << "accepted: " << to;
    } catch (const data::DatasetError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_GT(e.line(), 0) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused("\"lap\": 1", "\"lap\": 2", "lap_metrics[0].lap");            // beyond laps_total
  refused("\"ticks\":", "\"ticks\": -1, \"x\":", "lap_metrics[0].ticks");
  refused("\"jerk_bin_mps3\": 0.01", "\"jerk_bin_mps3\": 0.02", "bin");
  refused("\"laps_total\": 1", "\"laps_total\": \"one\"", "laps_total");
  {
    // A lap twice in one summary.
    const EnduranceResult two = run_endurance(replica(), oracle_run(2, 2));
    text = endurance_json(two);
    refused("\"lap\": 2", "\"lap\": 1", "lap_metrics[1].lap: lap 1 again (lap_metrics[0])");
  }
  refused("\"lap_metrics\": [", "\"lap_metrics\": [}", "");              // syntax
}

// A suite (the same run on several tracks) sharded and merged is the unsharded suite, and its
// totals count every track's laps.
TEST(Endurance, ASuiteShardedAndMergedIsTheUnshardedSuite) {
  static const sim::Track reversed = sim::Track::load("assets/tracks/heldout/test_track_reversed.yaml");
  const std::vector<const sim::Track*> tracks{&replica(), &reversed};
  std::vector<EnduranceResult> whole;
  for (const sim::Track* t : tracks) whole.push_back(run_endurance(*t, oracle_run(2, 9)));
  const std::string expected = suite_json(whole);
  const nlohmann::json j = nlohmann::json::parse(expected);
  EXPECT_EQ(j["tracks"], 2);
  EXPECT_EQ(j["laps"], 4);
  EXPECT_EQ(j["laps_failed"], whole[0].run.laps_failed() + whole[1].run.laps_failed());
  ASSERT_EQ(j["suite"].size(), 2u);
  EXPECT_EQ(j["suite"][1]["track"], reversed.name());
  std::vector<std::vector<EnduranceResult>> files;
  for (int i : {2, 1}) {
    std::vector<EnduranceResult> shard;
    for (const sim::Track* t : tracks) shard.push_back(run_endurance(*t, oracle_run(2, 9, {i, 2})));
    files.push_back(read_endurance_json(temp_file("suite" + std::to_string(i) + ".json", suite_json(shard))));
    EXPECT_EQ(files.back().size(), 2u);
  }
  // The merge keeps the tracks in the order they first appear: shard 2's file lists them in run order too.
  EXPECT_EQ(suite_json(merge_endurance_files(files, {"s2.json", "s1.json"})), expected);
}

TEST(Endurance, AShardIsIOfNWithIBetweenOneAndN) {
  EXPECT_EQ(EnduranceShard::parse("2/4").index, 2);
  EXPECT_EQ(EnduranceShard::parse("2/4").count, 4);
  for (const char* bad : {"0/4", "5/4", "1/0", "1", "a/b", "1/2x", "-1/2", "/2", "1/"})
    EXPECT_THROW(EnduranceShard::parse(bad), std::invalid_argument) << bad;
  const EnduranceShard s = EnduranceShard::parse("2/3");
  EXPECT_FALSE(s.has(1));
  EXPECT_TRUE(s.has(2));
  EXPECT_FALSE(s.has(3));
  EXPECT_TRUE(s.has(5));
}

TEST(JerkHistogram, MergedHistogramsGiveThePercentileOfAllSamples) {
  JerkHistogram a, b, all;
  for (int i = 0; i < 1000; ++i) {
    const double x = 0.0137 * i;
    (i % 3 == 0 ? a : b).add(x);
    all.add(x);
  }
  JerkHistogram merged = a;
  merged.merge(b);
  EXPECT_EQ(merged.count(), 1000u);
  EXPECT_EQ(merged.percentile_mps3(99.0), all.percentile_mps3(99.0));
  // rank floor(0.99 * 999) = 989: 0.0137 * 989 = 13.5493 -> bin 1354, upper edge 13.55
  EXPECT_NEAR(all.percentile_mps3(99.0), 13.55, 1e-9);
  EXPECT_EQ(JerkHistogram().percentile_mps3(99.0), 0.0);
}

/// The wrapped policy's target speed, except 0 from `from_s` to `to_s` of each lap: a speed
/// network that stops the car where there is nothing to stop for.
class StopsInTheOpen : public rt::SpeedPolicy {
 public:
  StopsInTheOpen(std::unique_ptr<rt::SpeedPolicy> inner, double from_s, double to_s)
      : inner_(std::move(inner)), from_s_(from_s), to_s_(to_s) {}
  double target_speed_mps(const cv::Mat& frame, const rt::PolicyContext& ctx) override {
    const double v = inner_->target_speed_mps(frame, ctx);
    return ctx.t_s >= from_s_ && ctx.t_s < to_s_ ? 0.0 : v;
  }
  void reset() override { inner_->reset(); }
  [[nodiscard]] const char* name() const override { return "stops in the open"; }

 private:
  std::unique_ptr<rt::SpeedPolicy> inner_;
  double from_s_, to_s_;
};

// A stop the expert would not make (a network's phantom stop) is counted, with where and when,
// and survives the JSON; the stops the oracle makes (closed barrier, triangle, stopped lead car,
// each a little behind the expert's own timing) are not.
TEST(Endurance, AStopTheExpertWouldNotMakeIsCountedWhereItHappens) {
  const EnduranceResult oracle = run_endurance(replica(), oracle_run(3, 3));
  int stops = 0;
  for (const LapMetrics& m : oracle.laps) stops += m.record.stops;
  EXPECT_GT(stops, 0) << "the seed should make the expert stop";
  EXPECT_EQ(oracle.unexplained_stops(), 0);

  // Lap 1 of seed 3 at t = 6-12 s: on the first straight, nothing ahead to stop for.
  EnduranceOptions opt = oracle_run(3, 3);
  opt.run.wrap_speed = [](std::unique_ptr<rt::SpeedPolicy> p, const sim::SimSession&) {
    return std::make_unique<StopsInTheOpen>(std::move(p), 6.0, 12.0);
  };
  const EnduranceResult phantom = run_endurance(replica(), opt);
  EXPECT_EQ(phantom.run.laps_failed(), 0);
  for (const LapMetrics& m : phantom.laps) {
    ASSERT_EQ(m.unexplained_stops.size(), 1u) << "lap " << m.record.index;
    EXPECT_GT(m.unexplained_stops[0].t_s, 6.0);
    EXPECT_LT(m.unexplained_stops[0].t_s, 12.0);
    EXPECT_GT(m.unexplained_stops[0].s_m, 0.0);
    EXPECT_GT(m.unexplained_stops[0].expert_stop_age_s, kUnexplainedStopLag_s);  // the expert was not stopping there
  }
  EXPECT_EQ(phantom.unexplained_stops(), 3);
  EXPECT_EQ(suite_totals({oracle, phantom}).unexplained_stops, 3);
  const EnduranceResult back = through_file(phantom, "phantom.json");
  EXPECT_EQ(endurance_json(back), endurance_json(phantom));
  EXPECT_EQ(back.laps[2].unexplained_stops[0].s_m, phantom.laps[2].unexplained_stops[0].s_m);
  EXPECT_EQ(back.laps[2].unexplained_stops[0].expert_stop_age_s, phantom.laps[2].unexplained_stops[0].expert_stop_age_s);
  EXPECT_NE(endurance_table(phantom).find("unexpl"), std::string::npos);
}

// `endurance --log` writes one episode per lap; replay starts a fresh core at each one.
TEST(Endurance, ARunLogOfSeveralEpisodesReplaysIdentically) {
  const std::string path = ::testing::TempDir() + "/endurance_test_episodes.jsonl";
  {
    runlog::RunLogWriter writer(path);
    EnduranceOptions opt = oracle_run(2, 4);
    opt.observer = [&](const rt::TickRecord& r) { writer.write(r); };
    (void)run_endurance(replica(), opt);
  }
  runlog::RunLog log = runlog::read_run_log(path);
  int episodes = 0;
  for (const auto& t : log.ticks) episodes += t.inputs.tick == 0;
  EXPECT_EQ(episodes, 2);
  const runlog::ReplayReport r = runlog::replay(log, rt::LoopConfig{});
  EXPECT_EQ(r.ticks, log.ticks.size());
  EXPECT_EQ(r.differing_ticks, 0u) << (r.first.empty() ? "" : r.first.front().field);
}

}  // namespace
}  // namespace sp::app
