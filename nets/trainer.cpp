#include "nets/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>

#include "nets/dataset/augment_crop.h"
#include "nets/metrics.h"
#include "nets/model_io.h"
#include "nets/preprocess.h"
#include "nets/sequence_predict.h"
#include "nets/train_log.h"
#include "nets/train_step.h"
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

double lr_at(const TrainConfig& cfg, long step, long total) {
  const double f = total > 0 ? static_cast<double>(step) / static_cast<double>(total) : 0.0;
  if (cfg.schedule == "step") return cfg.lr * std::pow(0.5, std::floor(3.0 * f));
  return cfg.lr * (0.05 + 0.95 * 0.5 * (1.0 + std::cos(M_PI * f)));
}

struct Validation {
  double mae = 0.0, accel_mae = 0.0;
};

Validation validate_epoch(Net& net, const ModelCard& card, const TrainingSet& set, int max_frames, double dt_s) {
  MaeAccumulator mae, acc;
  std::size_t used = 0;
  for (const auto& seq : set.val) {
    if (max_frames > 0 && used >= static_cast<std::size_t>(max_frames)) break;
    auto pred = predict_frames(net, card, [&](std::size_t k) { return load_frame(set, seq.frames[k]); }, seq.frames.size());
    std::vector<double> label;
    for (const auto& f : seq.frames) label.push_back(f.label);
    const double unit = is_speed(card.net.arch) ? kMpsToKph : 1.0;
    for (std::size_t k = 0; k < pred.size(); ++k) mae.add(pred[k] * unit, label[k] * unit);
    if (is_speed(card.net.arch)) {
      auto ap = central_accel(pred, dt_s), al = central_accel(label, dt_s);
      for (std::size_t k = 0; k < ap.size(); ++k) acc.add(ap[k], al[k]);
    }
    used += seq.frames.size();
  }
  return {mae.mean(), is_speed(card.net.arch) ? acc.mean() : 0.0};
}

}  // namespace

void TrainConfig::validate() const {
  auto fail = [](const std::string& w) { throw std::invalid_argument("train: " + w); };
  if (data_dirs.empty()) fail("--data: at least one dataset directory");
  arch_from_string(arch);
  if (out.empty()) fail("--out: model path required");
  if (epochs < 1) fail("--epochs must be >= 1");
  if (window < 2) fail("--window must be >= 2");
  if (batch < 1) fail("--batch must be >= 1");
  if (!(lr > 0.0)) fail("--lr must be > 0");
  if (schedule != "cosine" && schedule != "step") fail("--schedule must be cosine or step");
  if (threads < 1) fail("--threads must be >= 1");
  if (lambda_reg < 0.0) fail("--lambda-reg must be >= 0");
  if (arch == "lstm" && lambda_p > 0.0) fail("--lambda-p must be 0 for arch lstm (use lstm_lp)");
  if (!(val_fraction > 0.0 && val_fraction < 1.0)) fail("--val-fraction must be in (0, 1)");
  if (patience < 1) fail("--patience must be >= 1");
  if (max_steps_per_epoch < 0) fail("--max-steps must be >= 0");
}

double TrainConfig::effective_lambda_p() const {
  if (lambda_p >= 0.0) return arch == "lstm_lp" ? lambda_p : 0.0;
  return arch == "lstm_lp" ? 5.0 : 0.0;
}

TrainReport train(const TrainConfig& cfg, std::ostream& progress) {
  cfg.validate();
  torch::set_num_threads(cfg.threads);
  torch::manual_seed(cfg.seed);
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
  so.val_fraction = cfg.val_fraction;
  so.seed = cfg.seed;
  TrainingSet set = build_training_set(cfg.data_dirs, so);
  const double dt_s = 1.0 / set.datasets.front().meta().camera.rate_hz;

  ModelCard card;
  card.output = speed ? "label_speed_mps" : "curvature_1pm";
  card.input.frame_w = set.datasets.front().meta().camera.width;
  card.input.frame_h = set.datasets.front().meta().camera.height;
  fit_normalization(set, card.input);
  double max_abs = 0.0, mean = 0.0;
  for (const auto& s : set.train)
    for (const auto& f : s.frames) max_abs = std::max(max_abs, std::abs(double(f.label))), mean += f.label;
  mean /= static_cast<double>(set.train_frames());
  card.label_scale = speed ? std::max(1.0, std::ceil(max_abs)) : std::max(0.01, max_abs);
  card.data_ids = set.ids();
  card.commit = git_commit();
  card.seed = cfg.seed;
  const LossWeights weights{cfg.effective_lambda_p(), cfg.lambda_reg};
  card.training = {{"epochs", cfg.epochs}, {"window", cfg.window}, {"batch", cfg.batch}, {"lr", cfg.lr},
                   {"schedule", cfg.schedule}, {"optimizer", "adam"}, {"lambda_p", weights.lambda_p},
                   {"lambda_reg", weights.lambda_reg}, {"lp_form", "mean_t((dY - dYhat)^2)"},
                   {"val_fraction", cfg.val_fraction}, {"patience", cfg.patience}, {"threads", cfg.threads},
                   {"max_steps_per_epoch", cfg.max_steps_per_epoch},
                   {"augment", {{"zoom_stop", cfg.zoom_stop}, {"zero_cap", cfg.zero_cap},
                                {"sub_crop", cfg.sub_crop}, {"filtering", cfg.filtering}}},
                   {"train_sequences", set.train.size()}, {"val_sequences", set.val.size()},
                   {"train_frames", set.train_frames()}, {"zoom_stop_sequences", set.zoom_stop_sequences},
                   {"dropped_sequences", set.dropped_sequences}, {"dropped_frames", set.dropped_frames}};

  Net net(default_spec(arch), speed ? static_cast<float>(mean / card.label_scale) : 0.0F);
  card.net = net.spec();  // validation reads the arch from the card
  card.parameter_count = net.parameter_count();
  torch::optim::Adam opt(net.module()->parameters(), torch::optim::AdamOptions(cfg.lr));
  std::mt19937_64 rng(cfg.seed);
  progress << "train " << cfg.arch << ": " << set.train.size() << " sequences (" << set.train_frames()
           << " frames, " << set.zoom_stop_sequences << " zoom-stop), " << set.val.size() << " validation; "
           << net.parameter_count() << " parameters; label scale " << card.label_scale << "\n";

  const auto W = static_cast<std::size_t>(cfg.window);
  std::vector<std::size_t> usable;
  std::size_t windows = 0;
  for (std::size_t i = 0; i < set.train.size(); ++i)
    if (set.train[i].frames.size() >= W) usable.push_back(i), windows += set.train[i].frames.size() / W;
  if (usable.size() < static_cast<std::size_t>(cfg.batch))
    throw std::invalid_argument("train: fewer usable sequences (>= window frames) than --batch");
  long steps_per_epoch = static_cast<long>(windows) / cfg.batch;
  if (cfg.max_steps_per_epoch > 0) steps_per_epoch = std::min<long>(steps_per_epoch, cfg.max_steps_per_epoch);
  const long total_steps = steps_per_epoch * cfg.epochs;

  TrainReport report;
  std::vector<double> step_loss;
  int since_best = 0;
  long global_step = 0;
  const int max_offset = card.input.frame_w - card.input.crop_w;
  for (int epoch = 1; epoch <= cfg.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::size_t> order = usable;
    std::shuffle(order.begin(), order.end(), rng);
    struct Lane { std::size_t seq = 0, pos = 0; int crop_x = 0; };
    std::vector<Lane> lanes(static_cast<std::size_t>(cfg.batch));
    std::size_t next = 0;
    auto assign = [&](Lane& l) {
      l.seq = order[next++];
      l.pos = set.train[l.seq].frames.size() % W;
      l.crop_x = cfg.sub_crop ? data::crop_offset(cfg.seed, epoch, l.seq, max_offset) : max_offset / 2;
    };
    for (auto& l : lanes) assign(l);
    LstmState state;
    EpochLog log;
    log.epoch = epoch;
    ProgressBar bar(progress, static_cast<std::size_t>(steps_per_epoch), "epoch " + std::to_string(epoch) + "/" + std::to_string(cfg.epochs));
    long step = 0;
    for (; step < steps_per_epoch; ++step) {
      auto x = torch::empty({cfg.batch, cfg.window, 3, card.input.crop_h, card.input.crop_w});
      auto y = torch::empty({cfg.batch, cfg.window});
      auto keep = torch::ones({1, cfg.batch, 1});
      bool exhausted = false;
      for (std::size_t b = 0; b < lanes.size(); ++b) {
        Lane& l = lanes[b];
        if (l.pos >= set.train[l.seq].frames.size()) {
          if (next >= order.size()) { exhausted = true; break; }
          assign(l);
          keep[0][static_cast<int64_t>(b)][0] = 0.0F;  // new sequence: zero this lane's state
        }
        const auto& frames = set.train[l.seq].frames;
        for (std::size_t t = 0; t < W; ++t) {
          const FrameRef& f = frames[l.pos + t];
          x[static_cast<int64_t>(b)][static_cast<int64_t>(t)].copy_(to_input(load_frame(set, f), card.input, l.crop_x));
          y[static_cast<int64_t>(b)][static_cast<int64_t>(t)] = f.label / static_cast<float>(card.label_scale);
        }
        l.pos += W;
      }
      if (exhausted) break;
      if (state.defined()) state = {state.h * keep, state.c * keep};
      const double lr = lr_at(cfg, global_step++, total_steps);
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      const StepResult r = train_step(net, opt, x, y, state, weights);
      if (!std::isfinite(r.total)) throw std::runtime_error("train: loss became non-finite at epoch " + std::to_string(epoch));
      step_loss.push_back(r.total);
      log.train_loss += r.total, log.train_mse += r.mse, log.train_lp += r.lp, log.lr = lr;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char extra[96];
      std::snprintf(extra, sizeof extra, "loss %.5f  %.0f frames/s", r.total,
                    static_cast<double>((step + 1) * cfg.batch * cfg.window) / secs);
      bar.update(static_cast<std::size_t>(step + 1), extra);
    }
    const double train_secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (step > 0) log.train_loss /= double(step), log.train_mse /= double(step), log.train_lp /= double(step);
    log.frames_per_s = static_cast<double>(step * cfg.batch * cfg.window) / train_secs;
    const Validation v = validate_epoch(net, card, set, cfg.val_max_frames, dt_s);
    log.val_mae = v.mae, log.val_accel_mae = v.accel_mae;
    log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char extra[128];
    std::snprintf(extra, sizeof extra, "loss %.5f  val MAE %.4f %s  %.0f frames/s", log.train_loss, log.val_mae,
                  speed ? "kph" : "1/m", log.frames_per_s);
    bar.finish(extra);
    report.epochs.push_back(log);

    card.metrics = {{"epoch", epoch}, {speed ? "val_speed_mae_kph" : "val_curvature_mae_1pm", log.val_mae},
                    {"train_frames_per_s", log.frames_per_s}};
    if (speed) card.metrics["val_accel_mae_mps2"] = log.val_accel_mae;
    save_model(cfg.out + ".last", net, card);
    if (report.epochs.size() == 1 || log.val_mae < report.best_val_mae) {
      report.best_val_mae = log.val_mae, report.best_epoch = epoch, since_best = 0;
      save_model(cfg.out, net, card);
    } else if (++since_best >= cfg.patience) {
      report.early_stopped = true;
      progress << "early stop: no validation improvement for " << cfg.patience << " epochs\n";
    }
    write_train_log(cfg.out, report.epochs, step_loss, speed);
    if (report.early_stopped) break;
  }
  return report;
}

}  // namespace sp::nets
