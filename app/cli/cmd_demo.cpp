// `speedpilot demo`: the live demo window (or headless with a script, a video and the lap table).
#include <cstdio>
#include <cstdlib>

#include "app/cli/commands.h"
#include "app/hud/demo_loop.h"

namespace sp::app {
namespace {

struct DemoArgs {
  std::string track;
  unsigned long long seed = 1;
  bool headless = false;
  std::string script;
  std::string video;
  std::string screenshot;
  double screenshot_t_s = 30.0;
  int laps = 1;
  double duration_s = 600.0;
  std::string policy = "net";
  std::string log;
  bool over_can = false;
};

int run_demo_cmd(const DemoArgs& a) {
  const std::string track_file = a.track.empty() ? asset_path("assets/tracks/test_track.yaml") : a.track;
  const sim::Track track = sim::Track::load(track_file);
  hud::DemoOptions o;
  o.run.seed = a.seed;
  o.laps = a.laps;
  o.max_time_s = a.duration_s;
  const char* display = std::getenv("DISPLAY");
  o.headless = a.headless || display == nullptr || *display == '\0';
  if (o.headless && !a.headless) std::printf("demo: no DISPLAY, running headless\n");
  if (!a.script.empty()) o.script = rt::OperatorScript::load(a.script);
  o.video = a.video;
  o.screenshot = a.screenshot;
  o.screenshot_t_s = a.screenshot_t_s;
  o.log = a.log;
  o.run.policy = a.policy;
  o.run.over_can = a.over_can;
  o.run.models_dir = asset_path("assets/models");
  o.run.explain = !o.headless || !a.video.empty() || !a.screenshot.empty();
  o.run.dbc_file = asset_path(o.run.dbc_file);
  o.run.loop.tree_file = asset_path(o.run.loop.tree_file);
  o.run.loop.speed_controller_file = asset_path(o.run.loop.speed_controller_file);
  std::printf("demo: track %s, seed %llu, policy %s%s, %d lap(s)%s\n", track.name().c_str(), a.seed,
              a.policy.c_str(), a.over_can ? " over CAN" : "", a.laps, o.headless ? ", headless" : "");
  const hud::DemoResult r = hud::run_demo(track, o);
  std::printf("%s", sim::format_lap_table(r.run).c_str());
  std::printf("demo: ended at t = %.1f s%s\n", r.end_t_s, r.quit ? " (quit)" : "");
  if (!a.video.empty()) std::printf("video: %s (%zu frames)\n", a.video.c_str(), r.video_frames);
  if (!a.screenshot.empty()) std::printf("screenshot: %s\n", a.screenshot.c_str());
  return r.run.laps_failed() == 0 ? 0 : 1;
}

}  // namespace

void register_demo(CLI::App& app) {
  auto a = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand("demo", "Live demo: camera + VisualBackProp, minimap, speed chart, supervisor, tree");
  cmd->add_option("--track", a->track, "Track file (default: assets/tracks/test_track.yaml)");
  cmd->add_option("--seed", a->seed, "Scenario seed")->capture_default_str();
  cmd->add_flag("--headless", a->headless, "No window (automatic without DISPLAY)");
  cmd->add_option("--script", a->script, "Operator script: lines `t_s key [down|up]` (default: `1.0 e`)");
  cmd->add_option("--video", a->video, "Write the HUD as an MJPG .avi (one frame per camera frame)");
  cmd->add_option("--screenshot", a->screenshot, "Write the window image as PNG at --screenshot-t");
  cmd->add_option("--screenshot-t", a->screenshot_t_s, "Simulated time of the screenshot [s]")->capture_default_str();
  cmd->add_option("--laps", a->laps, "Laps to drive")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--duration", a->duration_s, "Stop after this much simulated time [s]")->capture_default_str();
  cmd->add_option("--policy", a->policy, "net (shipped models) or oracle (privileged expert)")
      ->check(CLI::IsMember({"net", "oracle"}))->capture_default_str();
  cmd->add_option("--log", a->log, "Write the run log (JSON lines)");
  cmd->add_flag("--over-can", a->over_can,
                "Drive the simulated car behind the CAN link (assets/can/speedpilot.dbc, virtual bus)");
  cmd->callback([a] {
    const int rc = run_demo_cmd(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sp::app
