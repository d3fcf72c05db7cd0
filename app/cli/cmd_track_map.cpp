// track map: draws a track's top-down map (PNG). In speedpilot-core (it loads OpenCV's image
// codecs); registered under the `track` command that cmd_track.cpp creates.
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/cli/commands.h"
#include "track_sim/map_renderer.h"
#include "track_sim/track.h"

namespace sp::app {

void register_track_map(CLI::App& app) {
  CLI::App* track = app.get_subcommand("track");
  struct MapArgs {
    std::string in;
    std::string out;
    double px_per_m = 5.0;
  };
  auto map = std::make_shared<MapArgs>();
  CLI::App* draw = track->add_subcommand("map", "Draw a track's top-down map (PNG)");
  draw->add_option("FILE", map->in, "Track YAML file")->required();
  draw->add_option("--out", map->out, "Output PNG")->required();
  draw->add_option("--px-per-m", map->px_per_m, "Scale")->check(CLI::Range(0.5, 40.0))->capture_default_str();
  draw->callback([map] {
    const sim::Track t = sim::Track::load(map->in);
    sim::MapStyle style;
    style.px_per_m = map->px_per_m;
    const sim::MapRenderer renderer(t, style);
    const std::string title = t.name() + "  lap " + std::to_string(static_cast<int>(std::lround(t.length_m()))) + " m";
    if (!cv::imwrite(map->out, renderer.render({}, title))) throw std::runtime_error("cannot write map " + map->out);
    std::printf("map: %s\n", map->out.c_str());
  });
}

}  // namespace sp::app
