// `speedpilot sim`: drive a driver around a track headless, print the lap table and summary.
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "app/cli/commands.h"
#include "common/units.h"
#include "track_sim/expert_run.h"
#include "track_sim/map_renderer.h"

namespace sp::app {
namespace {

struct SimArgs {
  std::string driver = "expert";
  int laps = 3;
  unsigned long long seed = 1;
  std::string track;
  std::string style = "normal";
  std::string map;
  std::string json;
};

int run_sim(const SimArgs& a) {
  if (a.driver != "expert")
    throw std::invalid_argument("--driver '" + a.driver + "': only 'expert' drives in `sim`; "
                                "the networks drive in `demo` and `endurance`");
  const std::string track_file = a.track.empty() ? asset_path("assets/tracks/test_track.yaml") : a.track;
  const sim::Track track = sim::Track::load(track_file);
  sim::ExpertRunOptions opt;
  opt.laps = a.laps;
  opt.sim.seed = a.seed;
  opt.style = a.style;
  sim::driver_style(a.style);  // validates the name before the run starts
  std::printf("track %s (%.1f m), driver expert/%s, seed %llu, %d laps\n", track.name().c_str(),
              track.length_m(), a.style.c_str(), a.seed, a.laps);
  opt.on_lap = [&](const sim::LapRecord& l) {
    std::fprintf(stderr, "\r  lap %d/%d  %.1f s  %s", l.index, a.laps, l.time_s(), l.valid() ? "ok  " : "FAIL");
    if (l.index == a.laps) std::fprintf(stderr, "\n");
  };
  const sim::RunSummary run = sim::run_expert_laps(track, opt);
  std::printf("%s", sim::format_lap_table(run).c_str());
  double total = 0.0;
  for (const auto& l : run.laps) total += l.time_s();
  std::printf("summary: %d/%zu laps valid, mean lap %.2f s, collisions %d, off-track %d, barrier violations %d\n",
              static_cast<int>(run.laps.size()) - run.laps_failed(), run.laps.size(),
              run.laps.empty() ? 0.0 : total / run.laps.size(), run.count(sim::LapEvent::Kind::Collision),
              run.count(sim::LapEvent::Kind::OffTrack), run.count(sim::LapEvent::Kind::BarrierViolation));
  if (!a.map.empty()) {
    sim::MapRenderer renderer(track);
    const std::string title = track.name() + "  expert/" + a.style + "  seed " + std::to_string(a.seed) +
                              "  " + std::to_string(a.laps) + " laps";
    if (!cv::imwrite(a.map, renderer.render(run.trajectory, title)))
      throw std::runtime_error("cannot write map " + a.map);
    std::printf("map: %s\n", a.map.c_str());
  }
  if (!a.json.empty()) {
    std::ofstream out(a.json);
    if (!out) throw std::runtime_error("cannot write " + a.json);
    out << sim::summary_json(run, track.name(), a.seed, "expert/" + a.style) << "\n";
    std::printf("json: %s\n", a.json.c_str());
  }
  return run.all_valid() ? 0 : 1;
}

}  // namespace

void register_sim(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand("sim", "Drive a driver around a track in the simulator (headless)");
  cmd->add_option("--driver", args->driver, "Who drives: expert")->capture_default_str();
  cmd->add_option("--laps", args->laps, "Number of laps")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", args->seed, "Scenario seed")->capture_default_str();
  cmd->add_option("--track", args->track, "Track file (default: assets/tracks/test_track.yaml)");
  cmd->add_option("--style", args->style, "Driver style: calm, normal, sporty")->capture_default_str();
  cmd->add_option("--map", args->map, "Write a top-down map PNG with the trajectory coloured by speed");
  cmd->add_option("--json", args->json, "Write the run summary as JSON");
  cmd->callback([args] {
    const int rc = run_sim(*args);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sp::app
