// `speedpilot track check|generate|reverse|map`: load a track file and print what it describes
// (or the error), write procedural tracks, write a track driven the other way, draw a track's map.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "app/cli/commands.h"
#include "common/units.h"
#include "track_sim/track.h"
#include "track_sim/track_generator.h"
#include "track_sim/track_loader.h"
#include "track_sim/track_reverse.h"
#include "track_sim/track_writer.h"
#include "track_sim/vehicle_params.h"

namespace sp::app {
namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text)) throw std::runtime_error("cannot write " + path);
}

/// FILE for one track; FILE's stem + "-000.yaml", "-001.yaml", ... for several.
std::string numbered(const std::string& out, int i, int count) {
  if (count == 1) return out;
  std::string stem = out;
  if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".yaml") stem.resize(stem.size() - 5);
  std::string num = std::to_string(i);
  if (num.size() < 3) num.insert(0, 3 - num.size(), '0');
  return stem + "-" + num + ".yaml";
}

void print_check(const std::string& file) {
  const sim::Track t = sim::Track::load(file);
  const auto& s = t.spec();
  std::printf("%s: ok\n  name %s, lap %.1f m, lane width %.1f m, speed limit %.0f kph, %d checkpoints\n",
              file.c_str(), s.name.c_str(), t.length_m(), s.lane_width_m, s.speed_limit_kph, s.checkpoints);
  double kmax = 0.0;
  for (double x = 0; x < t.length_m(); x += 0.25) kmax = std::max(kmax, std::abs(t.centreline().curvature_at(x)));
  std::printf("  %zu segments, tightest turn radius %.1f m\n", s.segments.size(), 1.0 / std::max(kmax, 1e-9));
  // The driven lane, chicane tapers included, against what the simulated car can turn.
  double lane_kmax = 0.0, lane_kmax_s = 0.0;
  for (double x = 0; x < t.length_m(); x += 0.25)
    if (const double k = std::abs(t.lane_curvature_1pm(x)); k > lane_kmax) {
      lane_kmax = k;
      lane_kmax_s = x;
    }
  const double car_r_min = 1.0 / sim::VehicleParams{}.max_curvature_1pm();
  char note[128] = "";
  if (lane_kmax * car_r_min > 1.0)
    std::snprintf(note, sizeof note, ", tighter than the simulated car turns (%.1f m): no driver holds the lane there",
                  car_r_min);
  std::printf("  tightest lane radius %.1f m (at s = %.1f m)%s\n", 1.0 / std::max(lane_kmax, 1e-9), lane_kmax_s, note);
  std::printf("  features: %zu barrier, %zu chicane (%zu cones), %zu jersey runs (%zu blocks), %zu triangle, "
              "%zu lead vehicle, %zu areas, %zu speed zones\n",
              s.barriers.size(), s.chicanes.size(), t.cones().size(), s.jerseys.size(), t.jersey_blocks().size(),
              s.triangles.size(), s.leads.size(), s.areas.size(), s.zones.size());
}

}  // namespace

void register_track(CLI::App& app) {
  CLI::App* track = app.add_subcommand("track", "Track files");
  track->require_subcommand(1);

  auto file = std::make_shared<std::string>();
  CLI::App* check = track->add_subcommand("check", "Load a track file and print its contents or the error");
  check->add_option("FILE", *file, "Track YAML file")->required();
  check->callback([file] { print_check(*file); });

  struct GenArgs {
    unsigned long long seed = 1;
    int count = 1;
    std::vector<double> lane_width;     ///< {W} or {MIN, MAX}; empty: the default
    std::vector<double> chicane_shift;  ///< {MIN, MAX}; empty: the default
    std::vector<double> chicane_ramp;   ///< {MIN, MAX}; empty: the default
    std::vector<int> jerseys;           ///< {MIN, MAX}; empty: the default
    std::string out;
  };
  auto gen = std::make_shared<GenArgs>();
  CLI::App* generate = track->add_subcommand(
      "generate", "Write procedural tracks (seed S, S+1, ...); with --count N > 1 FILE-000.yaml, FILE-001.yaml, ...");
  generate->add_option("--seed", gen->seed, "Seed of the first track")->capture_default_str();
  generate->add_option("--count", gen->count, "Number of tracks")->check(CLI::Range(1, 10000))->capture_default_str();
  generate
      ->add_option("--lane-width", gen->lane_width,
                   "Lane width W (default 4.0 m), or MIN MAX: each track's drawn from its seed in 0.1 m steps")
      ->expected(1, 2);
  generate
      ->add_option("--chicane-shift", gen->chicane_shift,
                   "MIN MAX: each chicane's lane shift drawn in this range, m (default 2.5 3.5)")
      ->expected(2);
  generate
      ->add_option("--chicane-ramp", gen->chicane_ramp,
                   "MIN MAX: each chicane taper's length drawn in this range, m (default 12 16; "
                   "lengthened where the lane would turn tighter than its half width)")
      ->expected(2);
  generate
      ->add_option("--jerseys", gen->jerseys,
                   "MIN MAX: runs of jersey barriers per track drawn in this range (default 1 2; "
                   "fewer where a track has no room)")
      ->expected(2);
  generate->add_option("--out", gen->out, "Output YAML file (the stem when --count > 1)")->required();
  generate->callback([gen] {
    sim::TrackGenConfig cfg;
    std::string option_args;  // the options as given, for the files' header
    auto record = [&option_args](const char* flag, const std::vector<double>& values) {
      if (values.empty()) return;
      option_args += std::string(" ") + flag;
      for (double v : values) {
        char buf[32];
        std::snprintf(buf, sizeof buf, " %g", v);
        option_args += buf;
      }
    };
    if (!gen->lane_width.empty()) {
      cfg.lane_width_m = gen->lane_width.front();
      if (gen->lane_width.size() == 2) cfg.lane_width_max_m = gen->lane_width.back();
    }
    if (!gen->chicane_shift.empty()) {
      cfg.chicane_shift_min_m = gen->chicane_shift.front();
      cfg.chicane_shift_max_m = gen->chicane_shift.back();
    }
    if (!gen->chicane_ramp.empty()) {
      cfg.chicane_ramp_min_m = gen->chicane_ramp.front();
      cfg.chicane_ramp_max_m = gen->chicane_ramp.back();
    }
    if (!gen->jerseys.empty()) {
      cfg.jerseys_min = gen->jerseys.front();
      cfg.jerseys_max = gen->jerseys.back();
    }
    record("--lane-width", gen->lane_width);
    record("--chicane-shift", gen->chicane_shift);
    record("--chicane-ramp", gen->chicane_ramp);
    record("--jerseys", std::vector<double>(gen->jerseys.begin(), gen->jerseys.end()));
    cfg.validate();  // out of the loader's bounds: "speedpilot: error: TrackGenConfig..."
    for (int i = 0; i < gen->count; ++i) {
      const unsigned long long seed = gen->seed + static_cast<unsigned long long>(i);
      const sim::TrackSpec spec = sim::generate_track(seed, cfg);
      const std::string path = numbered(gen->out, i, gen->count);
      write_text(path, sim::track_yaml(spec, "Generated by `speedpilot track generate --seed " + std::to_string(seed) +
                                                 option_args + "` (docs/track_format.md, \"Procedural tracks\")."));
      sim::Track::load(path);  // what was written loads back
      double lap = 0.0;
      for (const auto& s : spec.segments) lap += s.length_m;
      std::printf("%s: seed %llu, lap %.1f m, %zu segments\n", path.c_str(), seed, lap, spec.segments.size());
    }
  });

  struct RevArgs {
    std::string in;
    std::string out;
  };
  auto rev = std::make_shared<RevArgs>();
  CLI::App* reverse = track->add_subcommand("reverse", "Write the same track driven the other way round");
  reverse->add_option("FILE", rev->in, "Track YAML file")->required();
  reverse->add_option("--out", rev->out, "Output YAML file")->required();
  reverse->callback([rev] {
    const sim::TrackSpec spec = sim::reverse_track(sim::load_track_spec(rev->in));
    const sim::Track built(spec);  // refuses before anything is written
    write_text(rev->out, sim::track_yaml(spec, "`speedpilot track reverse " + rev->in +
                                                   "`: the same road driven the other way round."));
    sim::Track::load(rev->out);
    std::printf("%s: %s reversed, lap %.1f m\n", rev->out.c_str(), rev->in.c_str(), built.length_m());
  });

}

}  // namespace sp::app
