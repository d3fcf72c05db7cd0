// How long the track loader takes to refuse each file that once cost it seconds and gigabytes
// (issues 12 and 15; the files are tests/support/loader_reproducers.h, whose refusals the unit
// tests check), and to load the shipped track. Each is run `--repeat` times; the median and the
// worst are printed next to the budget the loader is held to (cheap checks before any geometry);
// exit 1 if a worst time is over its budget.
//   build/bin/track_loader_bench [--repeat 5]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "support/loader_reproducers.h"
#include "track_sim/track.h"
#include "track_sim/track_loader.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Timing {
  double median_s = 0.0;
  double worst_s = 0.0;
  std::string outcome;
};

Timing time_it(const std::function<void()>& load, int repeat) {
  std::vector<double> t;
  std::string outcome = "accepted";
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    try {
      load();
      outcome = "accepted";
    } catch (const sp::sim::TrackFileError& e) {
      outcome = std::string(e.what()).substr(0, 72);
    }
    t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.back(), outcome};
}

int over_budget = 0;

void row(const std::string& name, const Timing& r, double budget_s) {
  over_budget += r.worst_s > budget_s ? 1 : 0;
  std::printf("%-40s %9.2f ms %9.2f ms %7.0f ms  %-4s %s\n", name.c_str(), r.median_s * 1e3, r.worst_s * 1e3,
              budget_s * 1e3, r.worst_s <= budget_s ? "ok" : "OVER", r.outcome.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::string(argv[i]) == "--repeat") repeat = std::max(1, std::stoi(argv[i + 1]));
  std::printf("%-40s %12s %12s %10s\n", "file", "median", "worst", "budget");
  for (const auto& file : sp::test::loader_reproducers())
    row(file.name, time_it([&] { sp::sim::Track t(sp::sim::parse_track_spec(file.yaml, "bad.yaml")); }, repeat),
        file.budget_s);
  row("/dev/zero", time_it([] { sp::sim::load_track_spec("/dev/zero"); }, repeat), 0.5);
  row("assets/tracks/test_track.yaml (loads)",
      time_it([] { sp::sim::Track::load("assets/tracks/test_track.yaml"); }, repeat), 1.0);
  if (over_budget > 0) std::printf("%d over budget\n", over_budget);
  return over_budget > 0 ? 1 : 0;
}
