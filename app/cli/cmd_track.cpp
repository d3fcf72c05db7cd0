// `speedpilot track check FILE`: load a track file and print what it describes, or the error.
#include <cstdio>

#include "app/cli/commands.h"
#include "common/units.h"
#include "track_sim/track.h"

namespace sp::app {

void register_track(CLI::App& app) {
  CLI::App* track = app.add_subcommand("track", "Track files");
  track->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  CLI::App* check = track->add_subcommand("check", "Load a track file and print its contents or the error");
  check->add_option("FILE", *file, "Track YAML file")->required();
  check->callback([file] {
    const sim::Track t = sim::Track::load(*file);
    const auto& s = t.spec();
    std::printf("%s: ok\n  name %s, lap %.1f m, lane width %.1f m, speed limit %.0f kph, %d checkpoints\n",
                file->c_str(), s.name.c_str(), t.length_m(), s.lane_width_m, s.speed_limit_kph, s.checkpoints);
    double kmax = 0.0;
    for (double x = 0; x < t.length_m(); x += 0.25) kmax = std::max(kmax, std::abs(t.centreline().curvature_at(x)));
    std::printf("  %zu segments, tightest turn radius %.1f m\n", s.segments.size(), 1.0 / std::max(kmax, 1e-9));
    std::printf("  features: %zu barrier, %zu chicane (%zu cones), %zu jersey runs (%zu blocks), %zu triangle, "
                "%zu lead vehicle, %zu areas, %zu speed zones\n",
                s.barriers.size(), s.chicanes.size(), t.cones().size(), s.jerseys.size(), t.jersey_blocks().size(),
                s.triangles.size(), s.leads.size(), s.areas.size(), s.zones.size());
  });
}

}  // namespace sp::app
