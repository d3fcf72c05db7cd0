// The speedpilot front end and speedpilot-core: the same commands, the file tools in-process,
// the stack's commands handed over with their arguments and exit status.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "app/cli/stack_commands.h"

namespace {

struct Output {
  int status = -1;
  std::string out;
};

Output run(const std::string& cmd) {
  Output r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

/// Sub-command names of a CLI11 --help text: the indented lines under a group heading other
/// than "Options:" ("Subcommands:", or a named group such as the front end's stack group).
std::set<std::string> subcommands(const std::string& help) {
  std::set<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool in_list = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != ' ') {  // a heading
      in_list = line.back() == ':' && line.rfind("Options", 0) != 0 && line.rfind("Usage", 0) != 0 &&
                line.rfind("POSITIONALS", 0) != 0;
      continue;
    }
    if (!in_list || line.size() < 3 || line[0] != ' ') continue;
    std::istringstream words(line);
    std::string name;
    words >> name;
    names.insert(name);
  }
  return names;
}

TEST(Cli, FrontEndListsEveryCommandOfTheCore) {
  const Output front = run(std::string(SPEEDPILOT_BIN) + " --help");
  const Output core = run(std::string(SPEEDPILOT_CORE_BIN) + " --help");
  ASSERT_EQ(front.status, 0) << front.out;
  ASSERT_EQ(core.status, 0) << core.out;
  EXPECT_EQ(subcommands(front.out), subcommands(core.out)) << front.out << "\n---\n" << core.out;
  for (const auto& c : sp::app::kStackCommands)
    EXPECT_NE(core.out.find(std::string(c.help)), std::string::npos) << c.name << ": help text differs from the core's";
}

TEST(Cli, FileToolsRunInTheFrontEnd) {
  const Output r = run("SPEEDPILOT_ROOT=. " + std::string(SPEEDPILOT_BIN) + " track check assets/tracks/test_track.yaml");
  EXPECT_EQ(r.status, 0) << r.out;
  const Output bad = run(std::string(SPEEDPILOT_BIN) + " can dump /nonexistent.dbc");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("/nonexistent.dbc"), std::string::npos) << bad.out;
}

TEST(Cli, TrackGenerateDrawsLaneWidthsFromARangeAndRefusesOneOutOfBounds) {
  const std::string out = ::testing::TempDir() + "cli_test_widths";
  const Output r = run(std::string(SPEEDPILOT_BIN) + " track generate --seed 101 --count 3 --lane-width 3 5 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  std::set<std::string> widths;
  for (const char* n : {"-000", "-001", "-002"}) {
    const Output check = run(std::string(SPEEDPILOT_BIN) + " track check " + out + n + ".yaml");
    ASSERT_EQ(check.status, 0) << check.out;
    const auto at = check.out.find("lane width ");
    ASSERT_NE(at, std::string::npos) << check.out;
    widths.insert(check.out.substr(at, 16));
    const Output header = run("head -1 " + out + n + ".yaml");
    EXPECT_NE(header.out.find("--lane-width 3 5"), std::string::npos) << header.out;  // reproducible
  }
  EXPECT_EQ(widths.size(), 3u) << "seeds 101-103 draw 4.1, 4.7 and 4.5 m";
  const Output bad = run(std::string(SPEEDPILOT_BIN) + " track generate --seed 1 --lane-width 5 3 --out " + out + "_bad.yaml");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("lane_width_max_m"), std::string::npos) << bad.out;
}

TEST(Cli, TrackGenerateRecordsTheJerseyOptionAndRefusesABackwardRange) {
  const std::string out = ::testing::TempDir() + "cli_test_jerseys.yaml";
  const Output r = run(std::string(SPEEDPILOT_BIN) + " track generate --seed 9201 --lane-width 3 5 --jerseys 3 5 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(run("cmp " + out + " assets/tracks/heldout/jerseys/gen_9201.yaml").status, 0);  // the suite's file
  const Output bad = run(std::string(SPEEDPILOT_BIN) + " track generate --seed 1 --jerseys 3 2 --out " + out + "_bad.yaml");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("jerseys_min: need 0 <= min <= max <= 12"), std::string::npos) << bad.out;
  EXPECT_NE(run("test -e " + out + "_bad.yaml").status, 0) << "nothing is written for a refused config";
}

TEST(Cli, TrackGenerateRecordsTheChicaneOptionsAndTrackCheckNamesALaneTheCarCannotTurn) {
  const std::string out = ::testing::TempDir() + "cli_test_chicanes.yaml";
  const Output r = run(std::string(SPEEDPILOT_BIN) + " track generate --seed 9101 --lane-width 3 5 --chicane-shift 2.5 4.8 "
                       "--chicane-ramp 8 12 --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(run("cmp " + out + " assets/tracks/heldout/chicanes/gen_9101.yaml").status, 0);  // the suite's file
  const Output check = run(std::string(SPEEDPILOT_BIN) + " track check " + out);
  ASSERT_EQ(check.status, 0) << check.out;
  EXPECT_NE(check.out.find("tightest lane radius"), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find("no driver holds the lane"), std::string::npos) << check.out;
  // A 4.5 m shift over 8 m turns a 4.5 m lane at ~3 m: legal (>= half the lane), but tighter than
  // the car's 3.8 m, so the check says so.
  const std::string steep = ::testing::TempDir() + "cli_test_steep.yaml";
  std::ofstream(steep) << "name: steep\nlane_width_m: 4.5\nsegments:\n  - straight: {length_m: 80}\n"
                          "  - arc: {radius_m: 14, angle_deg: 180}\n  - straight: {length_m: 80}\n"
                          "  - arc: {radius_m: 14, angle_deg: 180}\nfeatures:\n"
                          "  - {type: chicane, s_m: 20, length_m: 40, shift_m: -4.5, ramp_m: 8}\n";
  const Output tight = run(std::string(SPEEDPILOT_BIN) + " track check " + steep);
  ASSERT_EQ(tight.status, 0) << tight.out;
  EXPECT_NE(tight.out.find("tighter than the simulated car turns (3.8 m): no driver holds the lane there"),
            std::string::npos)
      << tight.out;
}

TEST(Cli, StackCommandsAreHandedOverWithTheirArgumentsAndExitStatus) {
  const Output help = run(std::string(SPEEDPILOT_BIN) + " endurance --help");
  EXPECT_EQ(help.status, 0) << help.out;
  EXPECT_NE(help.out.find("--over-can"), std::string::npos) << help.out;  // the core's own option list
  const Output bad = run(std::string(SPEEDPILOT_BIN) + " endurance --laps nope");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("--laps"), std::string::npos) << bad.out;
  const Output all = run(std::string(SPEEDPILOT_BIN) + " --help-all");
  EXPECT_EQ(all.status, 0);
  EXPECT_NE(all.out.find("--over-can"), std::string::npos);
}

// What docs/scaling.md tells a user to run: shards in separate processes, then merge; the
// merged summary is the unsharded run's, byte for byte.
TEST(Cli, EnduranceShardsRunAsProcessesAndMergeIntoTheWholeRun) {
  const std::string dir = ::testing::TempDir() + "/cli_test_shards";
  (void)run("rm -rf " + dir + " && mkdir -p " + dir);
  const std::string base = "SPEEDPILOT_ROOT=. " + std::string(SPEEDPILOT_BIN) +
                           " endurance --policy oracle --camera chase --laps 2 --seed 3";
  ASSERT_EQ(run(base + " --json " + dir + "/whole.json").status, 0);
  for (const char* i : {"1", "2"}) {
    const Output r = run(base + " --shard " + i + "/2 --json " + dir + "/" + i + ".json");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find(std::string("(shard ") + i + "/2)"), std::string::npos) << r.out;
  }
  const Output merged = run(std::string(SPEEDPILOT_BIN) + " endurance merge " + dir + "/2.json " + dir + "/1.json --json " +
                            dir + "/merged.json");
  ASSERT_EQ(merged.status, 0) << merged.out;
  EXPECT_NE(merged.out.find("2 laps from 2 summaries"), std::string::npos) << merged.out;
  EXPECT_EQ(run("cmp " + dir + "/whole.json " + dir + "/merged.json").status, 0);
  const Output missing = run(std::string(SPEEDPILOT_BIN) + " endurance merge " + dir + "/1.json");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.out.find("lap 2 of 2 is in none of the summaries"), std::string::npos) << missing.out;
  const Output bad = run(base + " --shard 3/2");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("1 <= I <= N"), std::string::npos) << bad.out;
}

// `eval` as a user runs it on a freshly recorded lap: each model's line names its own metric
// (a SpeedNet's speed MAE, LateralNet's curvature MAE, never the other's), and the JSON holds them.
TEST(Cli, EvalPrintsEachModelsOwnMetric) {
  const std::string dir = ::testing::TempDir() + "/cli_test_eval";
  (void)run("rm -rf " + dir + " && mkdir -p " + dir);
  const std::string sp = "SPEEDPILOT_ROOT=. " + std::string(SPEEDPILOT_BIN);
  const Output rec = run(sp + " record --track assets/tracks/test_track.yaml --laps 1 --seed 7 --no-lateral-aug --out " + dir + "/ds");
  ASSERT_EQ(rec.status, 0) << rec.out;
  const Output ev = run(sp + " eval --model assets/models/speednet assets/models/lateralnet --data " + dir +
                        "/ds --threads 1 --json " + dir + "/eval.json");
  ASSERT_EQ(ev.status, 0) << ev.out;
  std::istringstream lines(ev.out);
  int speed_lines = 0, curvature_lines = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("speed MAE") != std::string::npos) {
      ++speed_lines;
      EXPECT_NE(line.find("lstm_lp"), std::string::npos) << line;
    }
    if (line.find("curvature MAE") != std::string::npos) {
      ++curvature_lines;
      EXPECT_NE(line.find("lateral"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(speed_lines, 1) << ev.out;
  EXPECT_EQ(curvature_lines, 1) << ev.out;
  EXPECT_EQ(ev.out.find("ego-speed head"), std::string::npos) << "the shipped SpeedNet has none";
  std::ifstream json(dir + "/eval.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"speed_mae_kph\""), std::string::npos);
  EXPECT_NE(text.find("\"curvature_mae_1pm\""), std::string::npos);
  EXPECT_EQ(text.find("\"ego_speed_mae_kph\""), std::string::npos);
}

}  // namespace
