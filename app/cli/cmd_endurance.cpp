// `speedpilot endurance`: the full stack over randomized laps; lap table, JSON, plots; exit
// non-zero when any lap fails. `--shard I/N` drives laps I, I+N, ... of the run;
// `speedpilot endurance merge F...` joins the shards' JSON summaries into the run's.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/cli/commands.h"
#include "plot/figure.h"
#include "app/runlog/run_log.h"
#include "app/endurance/endurance.h"
#include "app/recording/recorder.h"
#include "common/units.h"

namespace sp::app {
namespace {

struct EnduranceArgs {
  int laps = 10;
  unsigned long long seed = 1;
  std::vector<std::string> tracks;
  std::string policy = "net";
  bool no_lateral_net = false;
  bool no_speed_net = false;
  std::string speed_model = "speednet", lateral_model = "lateralnet";
  std::string json;
  std::string plots;
  std::string log;
  std::string camera = "forward";
  bool over_can = false;
  std::string shard = "1/1";
};

struct MergeArgs {
  std::vector<std::string> files;
  std::string json;
};

void write_plots(const EnduranceResult& r, const std::string& dir) {
  std::filesystem::create_directories(dir);
  // Speed vs arc length: every lap (thin) against the expert's (dashed), first 6 laps.
  plot::Figure fig(1, 1, 1400, 600);
  fig.title("Speed vs arc length: stack (" + r.policy + ") vs expert");
  plot::Panel& p = fig.panel(0, 0).xlabel("s [m]").ylabel("v [kph]");
  const std::size_t shown = std::min<std::size_t>(r.laps.size(), 6);
  for (std::size_t k = 0; k < shown; ++k) {
    const LapMetrics& m = r.laps[k];
    std::vector<double> s, v, ve;
    for (std::size_t i = 0; i < m.speed_by_s_mps.size(); ++i) {
      s.push_back(static_cast<double>(i));
      v.push_back(mps_to_kph(m.speed_by_s_mps[i]));
      ve.push_back(mps_to_kph(m.expert_by_s_mps[i]));
    }
    const plot::Color c = plot::palette(k);
    p.line(s, ve, k == 0 ? "expert" : "", c, plot::LineStyle::kDashed, 1);
    p.line(s, v, "lap " + std::to_string(m.record.index), c, plot::LineStyle::kSolid, 2);
  }
  fig.save(dir + "/speed_vs_s.png");
  // Lap times vs the expert's.
  plot::Figure ft(1, 1, 1000, 450);
  ft.title("Lap time");
  std::vector<double> lap, t, te;
  for (const LapMetrics& m : r.laps) {
    lap.push_back(m.record.index);
    t.push_back(m.record.time_s());
    te.push_back(m.expert_time_s);
  }
  ft.panel(0, 0).xlabel("lap").ylabel("t [s]").line(lap, te, "expert", plot::kGray, plot::LineStyle::kDashed)
      .line(lap, t, r.policy);
  ft.save(dir + "/lap_times.png");
}

/// What a run and a merge print: the lap table and the run's figures.
void print_result(const EnduranceResult& r) {
  std::printf("%s", endurance_table(r).c_str());
  using K = sim::LapEvent::Kind;
  std::printf("summary: %d laps completed, %d failed, collisions %d, off-track %d, barrier violations %d, "
              "interventions %d, emergency brakes %d, takeover requests %d, takeovers %d\n",
              r.run.laps_completed(), r.run.laps_failed(), r.run.count(K::Collision), r.run.count(K::OffTrack),
              r.run.count(K::BarrierViolation), r.run.count(K::Intervention), r.run.count(K::EmergencyBrake),
              r.takeover_requests(), r.run.count(K::Takeover));
  std::printf("engaged %.1f%% of the run; longest stand at rest while engaged %.1f s; unexplained stops %d\n",
              100.0 * r.engaged_fraction, r.max_standing_engaged_s, r.unexplained_stops());
  for (const LapMetrics& m : r.laps)
    for (const UnexplainedStop& u : m.unexplained_stops)
      if (std::isfinite(u.expert_stop_age_s))
        std::printf("  unexplained stop: lap %d, t %.2f s, s %.1f m; the expert last would have stopped %.1f s before\n",
                    m.record.index, u.t_s, u.s_m, u.expert_stop_age_s);
      else
        std::printf("  unexplained stop: lap %d, t %.2f s, s %.1f m; the expert would not have stopped in this lap\n",
                    m.record.index, u.t_s, u.s_m);
  if (r.can) {
    std::printf("CAN: %llu frames, counter errors %llu, checksum errors %llu, timeouts %llu\n",
                static_cast<unsigned long long>(r.can->frames), static_cast<unsigned long long>(r.can->counter_errors),
                static_cast<unsigned long long>(r.can->checksum_errors),
                static_cast<unsigned long long>(r.can->timeouts));
  }
  std::printf("comfort: accel %.2f .. %.2f m/s^2 outside emergencies, filtered jerk p99 %.2f m/s^3; "
              "lap time %.1f%% of the expert's\n",
              r.accel_min_mps2, r.accel_max_mps2, r.jerk_p99_mps3, 100.0 * r.lap_time_ratio);
}

/// A suite's totals (several tracks): what the suite JSON's top level holds.
void print_suite(const std::vector<EnduranceResult>& tracks) {
  if (tracks.size() < 2) return;
  std::printf("\n track                      laps  failed  collisions  off-track  ebrakes  tor  takeovers  unexpl  engaged\n");
  for (const EnduranceResult& r : tracks) {
    const SuiteTotals t = suite_totals({r});
    std::printf(" %-24s  %5d  %6d  %10d  %9d  %7d  %3d  %9d  %6d  %6.1f%%\n", r.track.c_str(), t.laps, t.laps_failed,
                t.collisions, t.off_track, t.emergency_brakes, t.takeover_requests, t.takeovers, t.unexplained_stops,
                100.0 * r.engaged_fraction);
  }
  const SuiteTotals all = suite_totals(tracks);
  std::printf("suite: %d tracks, %d laps, %d failed (%.2f per 100 laps), collisions %d, emergency brakes %d, "
              "takeover requests %d, unexplained stops %d, engaged %.1f%%\n",
              all.tracks, all.laps, all.laps_failed, all.failed_per_100(), all.collisions, all.emergency_brakes,
              all.takeover_requests, all.unexplained_stops, 100.0 * all.engaged_fraction);
}

void write_json(const std::vector<EnduranceResult>& tracks, const std::string& path) {
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << suite_json(tracks) << "\n";
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
  std::printf("json: %s\n", path.c_str());
}

int merge(const MergeArgs& a) {
  std::vector<std::vector<EnduranceResult>> files;
  for (const std::string& f : a.files) files.push_back(read_endurance_json(f));
  const std::vector<EnduranceResult> tracks = merge_endurance_files(files, a.files);
  for (const EnduranceResult& r : tracks) {
    std::printf("endurance merge: track %s, %d laps from %zu summaries, seed %llu, policy %s%s\n", r.track.c_str(),
                r.laps_total, a.files.size(), static_cast<unsigned long long>(r.seed), r.policy.c_str(),
                r.over_can ? " over CAN" : "");
    print_result(r);
  }
  print_suite(tracks);
  write_json(tracks, a.json);
  return suite_totals(tracks).laps_failed == 0 ? 0 : 1;
}

int run(const EnduranceArgs& a) {
  const std::vector<std::string> track_files =
      a.tracks.empty() ? std::vector<std::string>{asset_path("assets/tracks/test_track.yaml")} : rec::track_files(a.tracks);
  if (track_files.size() > 1 && !a.plots.empty())
    throw std::invalid_argument("endurance --plots: one track at a time (" + std::to_string(track_files.size()) +
                                " tracks given)");
  std::vector<sim::Track> loaded;
  for (const std::string& f : track_files) loaded.push_back(sim::Track::load(f));  // every file checked before a lap
  EnduranceOptions opt;
  opt.laps = a.laps;
  opt.shard = EnduranceShard::parse(a.shard);
  rt::SimRunOptions& ro = opt.run;
  ro.seed = a.seed;
  ro.policy = a.policy;
  ro.lateral_net = !a.no_lateral_net;
  ro.speed_net = !a.no_speed_net;
  ro.camera = a.camera;
  ro.over_can = a.over_can;
  ro.models_dir = asset_path("assets/models");
  ro.speed_model = a.speed_model;
  ro.lateral_model = a.lateral_model;
  ro.car.op = rt::safety_driver_operator();
  ro.dbc_file = asset_path(ro.dbc_file);
  ro.loop.tree_file = asset_path(ro.loop.tree_file);
  ro.loop.speed_controller_file = asset_path(ro.loop.speed_controller_file);
  std::unique_ptr<runlog::RunLogWriter> log;
  if (!a.log.empty()) {
    runlog::RunLogHeader h;
    h.track = loaded.size() == 1 ? loaded.front().name() : "suite of " + std::to_string(loaded.size()) + " tracks";
    h.seed = a.seed;
    h.policy = a.policy;
    log = std::make_unique<runlog::RunLogWriter>(a.log, h);
    opt.observer = [&](const rt::TickRecord& r) { log->write(r); };
  }
  opt.on_lap = [](int done, int total, const sim::LapRecord& l) {
    std::fprintf(stderr, "\r  lap %d/%d  %.1f s  %s   ", done, total, l.time_s(), l.valid() ? "ok" : "FAIL");
    if (done == total) std::fprintf(stderr, "\n");
  };
  std::vector<EnduranceResult> results;
  for (const sim::Track& track : loaded) {  // a suite: the same run on every track
    std::printf("endurance: track %s, %d laps%s, seed %llu, policy %s%s%s%s, camera %s\n", track.name().c_str(),
                a.laps, opt.shard.whole() ? "" : (" (shard " + a.shard + ")").c_str(), a.seed, a.policy.c_str(),
                a.no_lateral_net ? " (lateral: oracle)" : "", a.no_speed_net ? " (speed: oracle)" : "",
                a.over_can ? " over CAN" : "", a.camera.c_str());
    results.push_back(run_endurance(track, opt));
    print_result(results.back());
  }
  print_suite(results);
  write_json(results, a.json);
  if (!a.plots.empty()) {
    write_plots(results.front(), a.plots);
    std::printf("plots: %s/speed_vs_s.png, %s/lap_times.png\n", a.plots.c_str(), a.plots.c_str());
  }
  return suite_totals(results).laps_failed == 0 ? 0 : 1;
}

}  // namespace

void register_endurance(CLI::App& app) {
  auto a = std::make_shared<EnduranceArgs>();
  CLI::App* cmd = app.add_subcommand("endurance", "Run the full stack over randomized laps; fail on any failed lap");
  cmd->add_option("--laps", a->laps, "Number of laps")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", a->seed, "Run seed (per-lap scenarios and appearance derive from it)")->capture_default_str();
  cmd->add_option("--track", a->tracks,
                  "Track file, folder of *.yaml tracks, or list file (*.txt, one path a line); repeatable. Several "
                  "tracks: a suite, the same run on each, one JSON (default: assets/tracks/test_track.yaml)");
  cmd->add_option("--policy", a->policy, "net (shipped models) or oracle (privileged expert)")
      ->check(CLI::IsMember({"net", "oracle"}))->capture_default_str();
  cmd->add_flag("--no-lateral-net", a->no_lateral_net, "Steer with the oracle instead of LateralNet");
  cmd->add_flag("--no-speed-net", a->no_speed_net, "Take the target speed from the oracle instead of SpeedNet");
  cmd->add_option("--speed-model", a->speed_model, "SpeedNet model: a name in assets/models or a path")
      ->capture_default_str();
  cmd->add_option("--lateral-model", a->lateral_model, "LateralNet model: a name in assets/models or a path")
      ->capture_default_str();
  cmd->add_option("--camera", a->camera, "forward (renderer) or chase (top-down view)")
      ->check(CLI::IsMember({"forward", "chase"}))->capture_default_str();
  cmd->add_flag("--over-can", a->over_can,
                "Drive the simulated car behind the CAN link (assets/can/speedpilot.dbc, virtual bus)");
  cmd->add_option("--json", a->json, "Write the summary JSON");
  cmd->add_option("--plots", a->plots, "Write speed-vs-s and lap-time plots into this folder");
  cmd->add_option("--log", a->log, "Write the run log (JSON lines, see docs/demo.md; one episode per lap)");
  cmd->add_option("--shard", a->shard,
                  "Drive laps I, I+N, I+2N, ... of the run (1 <= I <= N); `endurance merge` joins the shards' --json")
      ->check([](const std::string& s) {
        try {
          EnduranceShard::parse(s);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      })
      ->capture_default_str();
  auto m = std::make_shared<MergeArgs>();
  CLI::App* merge_cmd = cmd->add_subcommand("merge", "Join the --json summaries of the shards of one run into the run's");
  merge_cmd->add_option("FILES", m->files, "Shard summaries (endurance --shard I/N --json F)")
      ->required()->check(CLI::ExistingFile);
  merge_cmd->add_option("--json", m->json, "Write the merged summary JSON");
  merge_cmd->callback([m] {
    const int rc = merge(*m);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
  cmd->callback([a, merge_cmd] {
    if (merge_cmd->parsed()) return;
    const int rc = run(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sp::app
