// `speedpilot record`: the expert drives randomized laps; frames + labels become a dataset.
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/recording/recorder.h"

namespace sp::app {
namespace {

struct RecordArgs {
  int laps = 20;
  unsigned long long seed = 1;
  std::vector<std::string> tracks;
  std::string style = "normal";
  std::string styles = "calm,normal,sporty";
  bool mix_styles = false;
  bool no_appearance_random = false;
  bool no_lateral_aug = false;
  std::string policy = "expert";
  std::string speed_model = "speednet", lateral_model = "lateralnet";
  std::string out;
};

std::vector<std::string> split_csv(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

rec::RecordSummary record_one(const RecordArgs& a, const std::string& track_file, std::uint64_t seed,
                              const std::string& out, const std::string& styles) {
  const sim::Track track = sim::Track::load(track_file);
  rec::RecordOptions o;
  o.laps = a.laps;
  o.seed = seed;
  o.styles = split_csv(styles);
  o.randomize_appearance = !a.no_appearance_random;
  o.lateral_aug = !a.no_lateral_aug && a.policy == "expert";  // on policy: the visited states instead
  o.track_file = track_file;
  o.policy = a.policy;
  o.models_dir = asset_path("assets/models");
  o.speed_model = a.speed_model;
  o.lateral_model = a.lateral_model;
  if (const std::string e = o.validate(); !e.empty()) throw std::invalid_argument(e);
  // Wall time is read here, at the edge, for the progress line only; the recording itself is
  // a function of the seed.
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  o.on_progress = [&](const rec::RecordProgress& p) {
    const double e = elapsed();
    const double eta = p.lap > 0 ? e / p.lap * (p.laps - p.lap) : 0.0;
    std::fprintf(stderr, "\r  lap %d/%d  %zu frames  sim %.0f s  elapsed %.0f s  ETA %.0f s   ", p.lap, p.laps, p.frames,
                 p.sim_time_s, e, eta);
    if (p.lap == p.laps) std::fprintf(stderr, "\n");
  };
  std::printf("record: track %s, %d laps, seed %llu, %s, styles %s, appearance %s, lateral aug %s -> %s\n",
              track.name().c_str(), a.laps, static_cast<unsigned long long>(seed),
              a.policy == "net" ? ("the networks drive (" + a.speed_model + ", " + a.lateral_model +
                                   "), the expert labels").c_str()
                                : "the expert drives",
              styles.c_str(), o.randomize_appearance ? "random" : "neutral", o.lateral_aug ? "on" : "off", out.c_str());
  install_sigint_stop();
  o.should_stop = [] { return stop_requested(); };
  const rec::RecordSummary s = rec::record_dataset(track, out, o);
  if (s.interrupted)
    std::printf("\ninterrupted (Ctrl-C) during lap %d: everything recorded so far is kept in %s (a valid dataset)\n",
                s.laps + 1, out.c_str());
  std::printf("summary: id %s\n  %d/%d laps valid, %zu sequences, %zu frames (%zu lateral_aug), %.0f s simulated in %.1f s\n",
              s.id.c_str(), s.laps_valid, s.laps, s.sequences, s.frames, s.lateral_frames, s.sim_time_s, elapsed());
  for (const auto& [cause, n] : s.stops_by_cause) std::printf("  stops behind %s: %d\n", cause.c_str(), n);
  if (a.policy == "net")
    std::printf("  the system drove %zu of %zu frames (%.1f %%)\n", s.engaged_frames, s.frames - s.lateral_frames,
                s.frames > s.lateral_frames ? 100.0 * double(s.engaged_frames) / double(s.frames - s.lateral_frames) : 0.0);
  return s;
}

void run_record(const RecordArgs& a) {
  const std::vector<std::string> tracks =
      a.tracks.empty() ? std::vector<std::string>{asset_path("assets/tracks/test_track.yaml")} : rec::track_files(a.tracks);
  const std::string styles = a.mix_styles ? a.styles : a.style;
  if (tracks.size() == 1) {
    record_one(a, tracks.front(), a.seed, a.out, styles);
    return;
  }
  // One dataset per track under OUT (train --data OUT takes them all).
  std::size_t frames = 0, sequences = 0;
  int laps = 0, valid = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const std::string name = sim::Track::load(tracks[i]).name();
    const rec::RecordSummary s =
        record_one(a, tracks[i], rec::track_seed(a.seed, i), rec::track_dataset_dir(a.out, i, name), styles);
    frames += s.frames, sequences += s.sequences, laps += s.laps, valid += s.laps_valid;
    if (s.interrupted) break;  // Ctrl-C: the tracks after this one are not started
  }
  std::printf("total: %zu tracks, %d/%d laps valid, %zu sequences, %zu frames -> %s\n", tracks.size(), valid, laps,
              sequences, frames, a.out.c_str());
}

}  // namespace

void register_record(CLI::App& app) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* cmd = app.add_subcommand(
      "record", "Record a dataset: the expert (or, with --policy net, the networks) drives randomized laps under the camera");
  cmd->add_option("--laps", args->laps, "Number of laps")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--seed", args->seed, "Scenario and appearance seed")->capture_default_str();
  cmd->add_option("--track", args->tracks,
                  "Track file, folder of *.yaml tracks, or list file (*.txt, one path a line); repeatable. "
                  "Several tracks: one dataset per track in OUT/<index>_<name> (default: assets/tracks/test_track.yaml)")
      ->take_all();
  auto* style = cmd->add_option("--style", args->style, "The expert's driver style, for every lap (calm | normal | sporty)")
                    ->capture_default_str();
  auto* mix = cmd->add_flag("--mix-styles", args->mix_styles, "Cycle the --styles list per lap instead of one style");
  cmd->add_option("--styles", args->styles, "With --mix-styles: the styles cycled per lap")
      ->capture_default_str()->needs(mix);
  style->excludes(mix);
  cmd->add_flag("--no-appearance-random", args->no_appearance_random, "Clear noon, no noise, no jitter");
  cmd->add_flag("--no-lateral-aug", args->no_lateral_aug, "Do not record lateral_aug frames");
  cmd->add_option("--policy", args->policy,
                  "Who drives: expert (the paper's data), or net: the networks drive under the supervisor and the "
                  "safety driver, each lap an episode, and the expert labels every frame with what it would command "
                  "there (on-policy relabelling, DAgger; no lateral_aug frames)")
      ->check(CLI::IsMember({"expert", "net"}))
      ->capture_default_str();
  cmd->add_option("--speed-model", args->speed_model, "With --policy net: SpeedNet model, a name in assets/models or a path")
      ->capture_default_str();
  cmd->add_option("--lateral-model", args->lateral_model, "With --policy net: LateralNet model, a name in assets/models or a path")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output dataset directory (new or empty)")->required();
  cmd->callback([args] { run_record(*args); });
}

}  // namespace sp::app
