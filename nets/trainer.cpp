#include "nets/trainer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include "nets/frame_cache.h"
#include "nets/model_io.h"
#include "nets/phase_e2e.h"
#include "nets/phase_frames.h"
#include "nets/phase_head.h"
#include "nets/train_run.h"
#include "nets/training_set.h"

namespace sp::nets {
namespace {

std::string git_commit() {
  std::string out;
  if (FILE* p = ::popen("git rev-parse --short HEAD 2>/dev/null", "r")) {
    char buf[64];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

// Per-channel mean / std of RGB in [0,1] over up to 64 frames spread over the training set.
void fit_normalization(const TrainingSet& set, InputSpec& spec) {
  std::vector<const FrameRef*> picks;
  const std::size_t total = set.train_frames(), want = std::min<std::size_t>(64, total);
  std::size_t i = 0, next = 0;
  for (const auto& s : set.train)
    for (const auto& f : s.frames) {
      if (picks.size() < want && i == next) {
        picks.push_back(&f);
        next = (picks.size() * total) / want;
      }
      ++i;
    }
  double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0}, n = 0;
  for (const FrameRef* f : picks) {
    cv::Mat m = load_frame(set, *f), d;
    m.convertTo(d, CV_64FC3, 1.0 / 255.0);
    const cv::Scalar mu = cv::mean(d), m2 = cv::mean(d.mul(d));
    for (int c = 0; c < 3; ++c) sum[2 - c] += mu[c], sq[2 - c] += m2[c];  // BGR -> RGB
    n += 1;
  }
  for (int c = 0; c < 3; ++c) {
    const double mu = sum[c] / n;
    spec.mean[static_cast<std::size_t>(c)] = static_cast<float>(mu);
    spec.std[static_cast<std::size_t>(c)] = static_cast<float>(std::sqrt(std::max(sq[c] / n - mu * mu, 1e-4)));
  }
}

// The motion input's difference scale (InputSpec::motion_std): the std per channel of
// consecutive training frames' difference, both normalized with `spec`, over 64 pairs spread
// over the training set as above.
void fit_motion_std(const TrainingSet& set, InputSpec& spec) {
  const std::size_t total = set.train_frames(), want = std::min<std::size_t>(64, total);
  double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0}, n = 0;
  std::size_t i = 0, next = 0, picked = 0;
  for (const auto& s : set.train)
    for (std::size_t k = 0; k < s.frames.size(); ++k, ++i) {
      if (picked >= want || i < next || k == 0) continue;
      cv::Mat a, b;
      load_frame(set, s.frames[k - 1]).convertTo(a, CV_64FC3, 1.0 / 255.0);
      load_frame(set, s.frames[k]).convertTo(b, CV_64FC3, 1.0 / 255.0);
      const cv::Mat d = b - a;
      const cv::Scalar mu = cv::mean(d), m2 = cv::mean(d.mul(d));
      for (int c = 0; c < 3; ++c) {
        const double sd = spec.std[static_cast<std::size_t>(2 - c)];  // BGR -> RGB
        sum[2 - c] += mu[c] / sd, sq[2 - c] += m2[c] / (sd * sd);
      }
      n += 1, next = (++picked * total) / want;
    }
  for (int c = 0; c < 3 && n > 0; ++c) {
    const double mu = sum[c] / n;
    spec.motion_std[static_cast<std::size_t>(c)] = static_cast<float>(std::sqrt(std::max(sq[c] / n - mu * mu, 1e-6)));
  }
}

// The input a run goes on with from `init`: its normalization and, for a motion input new in
// this run, the difference scale fitted on this run's data.
InputSpec inherited_input(const LoadedModel& init, const Net& net, const TrainingSet& set) {
  InputSpec in = init.card.input;
  if (net.spec().motion_input && !init.card.net.motion_input) fit_motion_std(set, in);
  return in;
}

}  // namespace

void TrainConfig::validate() const {
  auto fail = [](const std::string& w) { throw std::invalid_argument("train: " + w); };
  if (data_dirs.empty()) fail("--data: at least one dataset directory");
  arch_from_string(arch);
  if (out.empty()) fail("--out: model path required");
  if (epochs < 1) fail("--epochs must be >= 1");
  if (window < 2) fail("--window must be >= 2");
  if (burn_in < 0) fail("--burn-in must be >= 0");
  if (frame_batch < 1) fail("--frame-batch must be >= 1");
  if (head_steps < 1) fail("--head-steps must be >= 1");
  if (head_rounds < 1 || head_rounds > head_steps) fail("--head-rounds must be in [1, head-steps]");
  if (!(head_lr > 0.0)) fail("--head-lr must be > 0");
  if (crop_copies < 1) fail("--crop-copies must be >= 1");
  if (cache_mb < 0) fail("--cache-mb must be >= 0");
  if (batch < 1) fail("--batch must be >= 1");
  if (!(lr > 0.0)) fail("--lr must be > 0");
  if (schedule != "cosine" && schedule != "step") fail("--schedule must be cosine or step");
  if (threads < 1) fail("--threads must be >= 1");
  if (lambda_reg < 0.0) fail("--lambda-reg must be >= 0");
  if (!(ego_weight >= 0.0 && ego_weight <= 1e3)) fail("--ego-weight must be in [0, 1000]");
  if (ego_weight > 0.0 && arch != "lstm" && arch != "lstm_lp") fail("--ego-weight is for lstm and lstm_lp");
  if (motion_input && arch == "lateral") fail("--motion-input is for SpeedNet (vanilla, lstm, lstm_lp)");
  if (arch == "lstm" && lambda_p > 0.0) fail("--lambda-p must be 0 for arch lstm (use lstm_lp)");
  if (!(val_fraction > 0.0 && val_fraction < 1.0)) fail("--val-fraction must be in (0, 1)");
  if (patience < 1) fail("--patience must be >= 1");
  if (max_steps_per_epoch < 0) fail("--max-steps must be >= 0");
  if (e2e_steps < 0) fail("--e2e-steps must be >= 0");
  if (e2e_rounds < 1 || (e2e_steps > 0 && e2e_rounds > e2e_steps)) fail("--e2e-rounds must be in [1, e2e-steps]");
  if (!(e2e_lr > 0.0)) fail("--e2e-lr must be > 0");
  if (e2e_window < 2 || e2e_window > 256) fail("--e2e-window must be in [2, 256]");
  if (e2e_burn_in < 0 || e2e_burn_in > 1024) fail("--e2e-burn-in must be in [0, 1024]");
  if (e2e_batch < 1 || e2e_batch > 256) fail("--e2e-batch must be in [1, 256]");
  if (e2e_accum < 1 || e2e_accum > 64) fail("--e2e-accum must be in [1, 64]");
  if ((e2e_steps > 0 || !e2e_from.empty()) && arch != "lstm" && arch != "lstm_lp")
    fail("--e2e-steps / --e2e-from are for lstm and lstm_lp");
  if (!e2e_from.empty() && e2e_steps < 1) fail("--e2e-from needs --e2e-steps >= 1");
  if (!e2e_from.empty() && !init_from.empty()) fail("--e2e-from and --init-from exclude each other");
  if (state_from_start && arch != "lstm" && arch != "lstm_lp") fail("--state-from-start is for lstm and lstm_lp");
  if (!(flip_probability >= 0.0 && flip_probability <= 1.0)) fail("--flip-probability must be in [0, 1]");
  if (!style.empty() && mix_styles) fail("--style and --mix-styles exclude each other");
}

double TrainConfig::effective_lambda_p() const {
  if (lambda_p >= 0.0) return arch == "lstm_lp" ? lambda_p : 0.0;
  return arch == "lstm_lp" ? 5.0 : 0.0;
}

namespace {

// Going on from a model with an ego-speed head or a motion input in a net without it would drop
// a trained part.
void refuse_dropped_part(const LoadedModel& from, Net& to, const std::string& path, const std::string& what) {
  if (from.card.net.ego_head && !to.spec().ego_head)
    throw std::invalid_argument(what + ": " + path + " has an ego-speed head; pass --ego-weight W > 0 to train it on");
  if (from.card.net.motion_input && !to.spec().motion_input)
    throw std::invalid_argument(what + ": " + path + " has a motion input; pass --motion-input to train it on");
}

TrainReport train_phases(const TrainConfig& cfg, std::ostream& progress, DataParallel& dp) {
  const Arch arch = arch_from_string(cfg.arch);
  const bool speed = is_speed(arch);

  TrainingSetOptions so;
  so.speed = speed;
  so.augment.zoom_stop.enabled = cfg.zoom_stop;
  so.augment.zero_cap.enabled = cfg.zero_cap;
  so.augment.sub_crop.enabled = cfg.sub_crop;
  so.augment.sub_crop.seed = cfg.seed;
  so.filtering = cfg.filtering;
  so.augment.filter.drop_hidden_restarts = cfg.filtering;
  so.augment.filter.drop_uninferable_frames = cfg.filtering;
  so.augment.flip.enabled = cfg.flip;
  so.augment.flip.probability = cfg.flip_probability;
  so.val_fraction = cfg.val_fraction;
  so.seed = cfg.seed;
  so.style = cfg.style;
  so.mix_styles = cfg.mix_styles;
  so.val_dirs = cfg.val_data;
  TrainingSet set = build_training_set(cfg.data_dirs, so);
  const double dt_s = 1.0 / set.datasets.front().meta().camera.rate_hz;

  ModelCard card;
  card.output = speed ? "label_speed_mps" : "curvature_1pm";
  card.input.frame_w = set.datasets.front().meta().camera.width;
  card.input.frame_h = set.datasets.front().meta().camera.height;
  fit_normalization(set, card.input);
  if (cfg.motion_input) fit_motion_std(set, card.input);
  double max_abs = 0.0, mean = 0.0;
  for (const auto& s : set.train)
    for (const auto& f : s.frames) max_abs = std::max(max_abs, std::abs(double(f.label))), mean += f.label;
  mean /= static_cast<double>(set.train_frames());
  card.label_scale = speed ? std::max(1.0, std::ceil(max_abs)) : std::max(0.01, max_abs);
  card.data_ids = set.ids();
  card.commit = git_commit();
  card.seed = cfg.seed;
  const LossWeights weights{cfg.effective_lambda_p(), cfg.lambda_reg, cfg.ego_weight};
  card.training = {{"epochs", cfg.epochs}, {"lr", cfg.lr},
                   {"schedule", cfg.schedule}, {"optimizer", "adam"}, {"lambda_p", weights.lambda_p},
                   {"lambda_reg", weights.lambda_reg}, {"lp_form", "mean_t((dY - dYhat)^2)"}, {"ego_weight", cfg.ego_weight},
                   {"motion_input", cfg.motion_input},
                   {"val_fraction", cfg.val_fraction}, {"patience", cfg.patience}, {"threads", cfg.threads},
                   {"max_steps_per_epoch", cfg.max_steps_per_epoch},
                   {"augment", {{"zoom_stop", cfg.zoom_stop}, {"zero_cap", cfg.zero_cap},
                                {"sub_crop", cfg.sub_crop}, {"filtering", cfg.filtering},
                                {"flip", cfg.flip}, {"flip_probability", cfg.flip_probability}}},
                   {"styles", set.styles},
                   {"val_data", set.val_ids()}, {"val_max_frames", cfg.val_max_frames},
                   {"train_sequences", set.train.size()}, {"val_sequences", set.val.size()},
                   {"val_frames", set.val_frames()},
                   {"train_frames", set.train_frames()}, {"zoom_stop_sequences", set.zoom_stop_sequences},
                   {"dropped_sequences", set.dropped_sequences}, {"dropped_frames", set.dropped_frames}};

  const bool recurrent = is_recurrent(arch);
  const bool e2e = cfg.e2e_steps > 0;
  std::string phases = "frames";
  if (recurrent) phases = !cfg.e2e_from.empty() ? "e2e (e2e_from)" : cfg.init_from.empty() ? "frames+head" : "head (init_from)";
  if (recurrent && e2e && cfg.e2e_from.empty()) phases += "+e2e";
  card.training["phases"] = phases;
  card.training["frame_batch"] = cfg.frame_batch;
  // Data parallel: the batches above are per rank; a step averages world_size of them.
  card.training["world_size"] = dp.world();
  card.training["global_frame_batch"] = cfg.frame_batch * dp.world();
  if (recurrent) card.training["global_batch"] = cfg.batch * dp.world();
  if (e2e) card.training["global_e2e_windows"] = cfg.e2e_batch * cfg.e2e_accum * dp.world();
  if (recurrent)
    card.training.update({{"head_steps", cfg.head_steps}, {"head_lr", cfg.head_lr}, {"batch", cfg.batch},
                          {"window", cfg.window}, {"burn_in", cfg.burn_in}, {"state_from_start", cfg.state_from_start},
                          {"crop_copies", cfg.crop_copies}, {"init_from", cfg.init_from}});
  if (e2e)
    card.training.update({{"e2e_steps", cfg.e2e_steps}, {"e2e_rounds", cfg.e2e_rounds}, {"e2e_lr", cfg.e2e_lr},
                          {"e2e_window", cfg.e2e_window}, {"e2e_burn_in", cfg.e2e_burn_in},
                          {"e2e_batch", cfg.e2e_batch}, {"e2e_accum", cfg.e2e_accum}, {"e2e_from", cfg.e2e_from}});
  const float bias = speed ? static_cast<float>(mean / card.label_scale) : 0.0F;
  NetSpec spec = default_spec(arch);
  spec.ego_head = cfg.ego_weight > 0.0;
  spec.motion_input = cfg.motion_input;
  Net net(spec, bias);
  card.net = net.spec();  // validation reads the arch from the card
  card.parameter_count = net.parameter_count();
  FrameCache cache(set, static_cast<std::size_t>(cfg.cache_mb) << 20);
  TrainReport report;
  std::vector<double> step_loss;
  Run run{cfg, progress, set, cache, dt_s, speed, report, step_loss, dp};
  card.training["resumed"] = cfg.resume;
  if (dp.enabled())
    progress << "data parallel: " << dp.world() << " ranks (c10d Gloo), " << set.train.size()
             << " training sequences dealt among them; global frame batch " << cfg.frame_batch * dp.world() << "\n";
  progress << "train " << cfg.arch << ": " << set.train.size() << " sequences (" << set.train_frames()
           << " frames, " << set.zoom_stop_sequences << " zoom-stop), " << set.val.size() << " validation ("
           << set.val_frames() << " frames" << (cfg.val_data.empty() ? "" : ", from --val-data") << "); "
           << net.parameter_count() << " parameters; label scale " << card.label_scale << "\n";

  if (!recurrent) {
    if (!cfg.init_from.empty()) {
      // Warm start (e.g. a DAgger round on the aggregated data): every parameter, the input
      // normalization and the label scale from a trained model of the same arch.
      LoadedModel init = load_model(cfg.init_from);
      if (init.card.net.arch != arch)
        throw std::invalid_argument("train --init-from: " + cfg.init_from + " is a " + to_string(init.card.net.arch) +
                                    " model; " + cfg.arch + " starts from a " + cfg.arch + " model");
      refuse_dropped_part(init, net, cfg.init_from, "train --init-from");
      copy_parameters(init.net, net, {}, "train --init-from");
      card.input = inherited_input(init, net, set);
      card.label_scale = init.card.label_scale;
      card.training["init_from_metrics"] = init.card.metrics;
    }
    frame_phase(run, net, card, cfg.out, {0.0, weights.lambda_reg});
    return report;
  }
  const std::vector<std::string> frame_part{"trunk.", "fc1.", "fc2."};
  if (!cfg.e2e_from.empty()) {
    // End to end only, from a trained recurrent model of the same arch.
    LoadedModel init = load_model(cfg.e2e_from);
    if (init.card.net.arch != arch)
      throw std::invalid_argument("train --e2e-from: " + cfg.e2e_from + " is a " + to_string(init.card.net.arch) +
                                  " model, expected " + cfg.arch);
    refuse_dropped_part(init, net, cfg.e2e_from, "train --e2e-from");
    copy_parameters(init.net, net, {}, "train --e2e-from");  // a head the source lacks starts fresh
    card.input = inherited_input(init, net, set);
    card.label_scale = init.card.label_scale;
    card.training["e2e_from_metrics"] = init.card.metrics;
    e2e_phase(run, net, card, weights);
    return report;
  }
  // Resume: the phases the last checkpoint (OUT.last) shows ended are not run again.
  const std::optional<PhaseState> last = cfg.resume ? read_phase_state(cfg.out + ".last") : std::nullopt;
  const bool frames_done = last && (last->phase == "head" || last->phase == "e2e");
  const bool head_done = last && (last->phase == "e2e" || (last->phase == "head" && last->finished));
  // Per-frame part for the recurrent nets: a vanilla net trained here, or a given one.
  std::string frames_model = cfg.init_from;
  if (frames_model.empty()) {
    NetSpec vspec = default_spec(Arch::kVanilla);
    vspec.motion_input = cfg.motion_input;
    Net vanilla(vspec, bias);
    ModelCard vcard = card;
    vcard.net = vanilla.spec();
    vcard.parameter_count = vanilla.parameter_count();
    frames_model = cfg.out + ".frames";
    if (!frames_done) frame_phase(run, vanilla, vcard, frames_model, {0.0, weights.lambda_reg});
    if (report.interrupted) return report;  // OUT.frames holds the per-frame part trained so far
    if (!dp.root()) {
      // Rank 0 wrote OUT.frames (its file system may not be this one): the head phase starts
      // from rank 0's parameters (broadcast); the normalization is this run's card's on every rank.
      copy_parameters(vanilla, net, frame_part, "train: frame part");
      if (!head_done) head_phase(run, net, card, weights);
      if (!e2e || report.interrupted) return report;
      e2e_phase(run, net, card, weights);  // starts from rank 0's best head (broadcast)
      return report;
    }
  }
  LoadedModel init = load_model(frames_model);
  if (init.card.net.arch != Arch::kVanilla && init.card.net.arch != arch)
    throw std::invalid_argument("train --init-from: " + frames_model + " is a " + to_string(init.card.net.arch) +
                                " model, expected vanilla or " + cfg.arch);
  // A vanilla model gives the per-frame part; a model of this arch every weight (the head phase
  // then goes on from its head, e.g. retrained with --state-from-start).
  if (init.card.net.arch == arch) refuse_dropped_part(init, net, frames_model, "train --init-from");
  copy_parameters(init.net, net, init.card.net.arch == arch ? std::vector<std::string>{} : frame_part, "train --init-from");
  card.input = inherited_input(init, net, set);  // the per-frame part was trained with this normalization and scale
  card.label_scale = init.card.label_scale;
  card.training["frames_model_metrics"] = init.card.metrics;
  if (!head_done) head_phase(run, net, card, weights);
  if (!e2e || report.interrupted) return report;
  if (last && last->phase == "e2e") {
    // Resumed end to end: OUT holds its best round, the checkpoint's card the head's figures.
    card.training["head_metrics"] = read_card(card_path(cfg.out + ".last")).training.value("head_metrics", nlohmann::json());
  } else {
    // End to end from the best head round (OUT holds it; the net holds the last round).
    LoadedModel best = load_model(cfg.out);
    copy_parameters(best.net, net, {}, "train: best head model");
    card.training["head_metrics"] = best.card.metrics;
  }
  e2e_phase(run, net, card, weights);
  return report;
}

}  // namespace

TrainReport train(const TrainConfig& cfg, std::ostream& progress_out) {
  cfg.validate();
  torch::set_num_threads(cfg.threads);
  torch::manual_seed(cfg.seed);
  DataParallel dp(cfg.dist);  // forms the group first: a missing rank is reported before the data loads
  std::ostringstream quiet;     // the other ranks' progress: rank 0 alone reports
  std::ostream& progress = dp.root() ? progress_out : quiet;
  TrainReport report = train_phases(cfg, progress, dp);
  if (dp.enabled()) {
    const DataParallel::Stats& g = dp.gradient_stats();
    char line[256];
    std::snprintf(line, sizeof line,
                  "data parallel: %llu gradient all-reduces, %.2f MB each in %llu bucket(s), mean %.2f ms (%.1f s of "
                  "the %.1f s since the group formed); %llu broadcasts, %.2f s\n",
                  static_cast<unsigned long long>(g.calls), g.calls ? g.bytes / 1e6 / static_cast<double>(g.calls) : 0.0,
                  static_cast<unsigned long long>(g.calls ? g.buckets / g.calls : 0), g.calls ? 1e3 * g.seconds / static_cast<double>(g.calls) : 0.0,
                  g.seconds, dp.seconds_since_start(), static_cast<unsigned long long>(dp.broadcast_stats().calls),
                  dp.broadcast_stats().seconds);
    progress << line;
  }
  return report;
}

}  // namespace sp::nets
