// How long each loader takes to refuse the files that once cost it seconds and gigabytes, or
// crashed it (issues 12 and 15; the files are tests/support/hostile_inputs.h, whose refusals the
// unit tests check without a clock), and to load what ships. Each is run `--repeat` times; the
// median and the worst are printed next to the budget the loader is held to (the cheap checks
// before any geometry, network or whole-file read); exit 1 if a worst time is over its budget.
//   build/bin/input_refusal_bench [--repeat 5]        (from the repository root)
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/recording/speed_log.h"
#include "nets/dataset/labels_csv.h"
#include "nets/dataset/metadata_json.h"
#include "nets/model_card.h"
#include "support/hostile_inputs.h"
#include "track_sim/track.h"
#include "track_sim/track_loader.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Timing {
  double median_s = 0.0;
  double worst_s = 0.0;
  std::string outcome;
};

std::string temp_prefix;  // the temporary directory + '/', cut from the messages printed

// Every loader's error derives from std::runtime_error and says FILE:LINE: field: reason.
Timing time_it(const std::function<void()>& load, int repeat) {
  std::vector<double> t;
  std::string outcome = "accepted";
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    try {
      load();
      outcome = "accepted";
    } catch (const std::runtime_error& e) {
      std::string what = e.what();
      if (what.rfind(temp_prefix, 0) == 0) what.erase(0, temp_prefix.size());
      outcome = what.substr(0, 72);
    }
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.back(), outcome};
}

int over_budget = 0;

void row(const std::string& name, const Timing& r, double budget_s) {
  over_budget += r.worst_s > budget_s ? 1 : 0;
  std::printf("%-42s %9.2f ms %9.2f ms %7.0f ms  %-4s %s\n", name.c_str(), r.median_s * 1e3, r.worst_s * 1e3,
              budget_s * 1e3, r.worst_s <= budget_s ? "ok" : "OVER", r.outcome.c_str());
}

std::string put(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--repeat") repeat = std::max(1, std::stoi(argv[i + 1]));
  const fs::path dir = fs::temp_directory_path() / ("sp_input_refusal_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  temp_prefix = dir.string() + "/";
  std::printf("%-42s %12s %12s %10s\n", "file", "median", "worst", "budget");

  std::printf("-- track files (speedpilot track check, and every command that loads a track)\n");
  for (const auto& file : sp::test::loader_reproducers())
    row(file.name, time_it([&] { sp::sim::Track t(sp::sim::parse_track_spec(file.yaml, "bad.yaml")); }, repeat),
        file.budget_s);
  row("/dev/zero", time_it([] { sp::sim::load_track_spec("/dev/zero"); }, repeat), 0.5);
  row("assets/tracks/test_track.yaml (loads)",
      time_it([] { sp::sim::Track::load("assets/tracks/test_track.yaml"); }, repeat), 1.0);

  std::printf("-- model cards (every command that loads a model)\n");
  nlohmann::json card = nlohmann::json::parse(std::ifstream("assets/models/speednet.json"));
  card["net"]["convs"][3]["out_channels"] = 1000000000;  // asked LibTorch for 1.15 TB
  const std::string wide = put(dir, "wide.json", card.dump(2));
  row("out_channels 1e9 (1.15 TB of weights)", time_it([&] { (void)sp::nets::read_card(wide); }, repeat), 0.1);
  const std::string deep_card = put(dir, "deep.json", sp::test::deeply_nested_json("{\"training\":", 100000, "}"));
  row("card nested 100 000 deep", time_it([&] { (void)sp::nets::read_card(deep_card); }, repeat), 0.5);
  row("assets/models/speednet.json (loads)",
      time_it([] { (void)sp::nets::read_card("assets/models/speednet.json"); }, repeat), 0.5);

  std::printf("-- datasets (train, eval, dataset stats) and speed logs (import)\n");
  const std::string deep_index =
      put(dir, "dataset.json", sp::test::deeply_nested_json("{\n\"format\":", 100000, "}"));
  row("dataset.json nested 100 000 deep", time_it([&] { (void)sp::data::parse_dataset_json(deep_index); }, repeat),
      0.5);
  const std::string labels =
      put(dir, "labels.csv", sp::test::csv_with_huge_line(sp::data::labels_csv_header(), 50u << 20));
  row("labels.csv with a 50 MB line", time_it([&] { (void)sp::data::read_labels_csv(labels); }, repeat), 0.5);
  const std::string log =
      put(dir, "speed.csv", sp::test::csv_with_huge_line("t_s,speed_mps\n0,1", 64u << 20, '7'));
  row("speed log with a 64 MB line", time_it([&] { (void)sp::rec::read_speed_log(log); }, repeat), 0.5);

  std::error_code ec;
  fs::remove_all(dir, ec);
  if (over_budget > 0) std::printf("%d over budget\n", over_budget);
  return over_budget > 0 ? 1 : 0;
}
