#include "nets/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <sstream>
#include <unordered_map>
#include <stdexcept>

#include "nets/dataset/augment_crop.h"
#include "nets/dataset/augment_zoom_stop.h"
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

// Decoded frames (before the zoom-stop zoom), kept up to a byte budget; beyond it, decodes.
class FrameCache {
 public:
  FrameCache(const TrainingSet& set, std::size_t budget_bytes) : set_(set), budget_(budget_bytes) {}
  cv::Mat get(const FrameRef& ref) {
    const std::uint64_t key = (std::uint64_t{ref.dataset} << 48) | (std::uint64_t{ref.seq} << 24) | ref.frame;
    cv::Mat raw;
    if (auto it = frames_.find(key); it != frames_.end()) {
      raw = it->second;
    } else {
      raw = set_.datasets.at(ref.dataset).frame(ref.seq, ref.frame);
      const std::size_t bytes = raw.total() * raw.elemSize();
      if (bytes_ + bytes <= budget_) frames_.emplace(key, raw), bytes_ += bytes;
    }
    return ref.zoom > 1.0F ? data::centre_zoom(raw, ref.zoom) : raw;
  }

 private:
  const TrainingSet& set_;
  std::size_t budget_, bytes_ = 0;
  std::unordered_map<std::uint64_t, cv::Mat> frames_;
};

// A window of `length` frames from frame `first` of a sequence; the last `counted` count.
struct Window {
  std::size_t seq = 0, first = 0, counted = 0;
};

// Length-weighted window draws over sequences of the given lengths (those >= length frames).
class WindowSampler {
 public:
  WindowSampler(const std::vector<std::size_t>& lengths, std::size_t window, std::size_t burn_in)
      : window_(window), burn_(burn_in) {
    for (std::size_t i = 0; i < lengths.size(); ++i)
      if (lengths[i] >= window + burn_in) {
        seqs_.push_back(i), lengths_.push_back(lengths[i]);
        starts_ += lengths[i] - window + 1;
        cumulative_.push_back(starts_);
      }
  }
  [[nodiscard]] bool empty() const { return seqs_.empty(); }
  [[nodiscard]] std::size_t length() const { return window_ + burn_; }
  Window draw(std::mt19937_64& rng) const {
    const std::size_t r = std::uniform_int_distribution<std::size_t>(0, starts_ - 1)(rng);
    const auto u = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), r) - cumulative_.begin());
    const std::size_t start = r - (u == 0 ? 0 : cumulative_[u - 1]);  // first counted frame
    Window w{seqs_[u], 0, length()};
    if (start >= burn_) w.first = start - burn_, w.counted = window_;
    if (w.first + length() > lengths_[u]) w.first = lengths_[u] - length();  // start < burn on a short sequence
    return w;
  }

 private:
  std::size_t window_, burn_, starts_ = 0;
  std::vector<std::size_t> seqs_, lengths_, cumulative_;
};

double lr_at(const TrainConfig& cfg, long step, long total) {
  const double f = total > 0 ? static_cast<double>(step) / static_cast<double>(total) : 0.0;
  if (cfg.schedule == "step") return cfg.lr * std::pow(0.5, std::floor(3.0 * f));
  return cfg.lr * (0.05 + 0.95 * 0.5 * (1.0 + std::cos(M_PI * f)));
}

struct Validation {
  double mae = 0.0, accel_mae = 0.0;
};

Validation validate_epoch(Net& net, const ModelCard& card, const TrainingSet& set, FrameCache& cache, int max_frames,
                          double dt_s) {
  MaeAccumulator mae, acc;
  std::size_t used = 0;
  for (const auto& seq : set.val) {
    if (max_frames > 0 && used >= static_cast<std::size_t>(max_frames)) break;
    auto pred = predict_frames(net, card, [&](std::size_t k) { return cache.get(seq.frames[k]); }, seq.frames.size());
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

void copy_frame_part(Net& from, Net& to) {
  torch::NoGradGuard no_grad;
  auto dst = to.module()->named_parameters();
  for (const auto& p : from.module()->named_parameters()) {
    const std::string& name = p.key();
    if (name.rfind("trunk.", 0) != 0 && name.rfind("fc1.", 0) != 0 && name.rfind("fc2.", 0) != 0) continue;
    torch::Tensor* d = dst.find(name);
    if (d == nullptr || d->sizes() != p.value().sizes())
      throw std::invalid_argument("train --init-from: parameter " + name + " does not match the new net");
    d->copy_(p.value());
  }
}

// The state of one run shared by both phases.
struct Run {
  const TrainConfig& cfg;
  std::ostream& progress;
  TrainingSet& set;
  FrameCache& cache;
  double dt_s;
  bool speed;
  TrainReport& report;
  std::vector<double>& step_loss;
  std::mt19937_64& rng;
};

// Phase 1: independent random frames. Trains `net` (vanilla or lateral) and saves it as `out`.
void frame_phase(Run& run, Net& net, ModelCard card, const std::string& out, const LossWeights& weights) {
  const TrainConfig& cfg = run.cfg;
  const TrainingSet& set = run.set;
  std::vector<std::size_t> cumulative;
  std::size_t total = 0;
  for (const auto& s : set.train) cumulative.push_back(total += s.frames.size());
  long steps_per_epoch = std::max<long>(1, static_cast<long>(total) / cfg.frame_batch);
  if (cfg.max_steps_per_epoch > 0) steps_per_epoch = std::min<long>(steps_per_epoch, cfg.max_steps_per_epoch);
  const long total_steps = steps_per_epoch * cfg.epochs;
  torch::optim::Adam opt(net.module()->parameters(), torch::optim::AdamOptions(cfg.lr));
  const int max_offset = card.input.frame_w - card.input.crop_w;
  const int first_epoch = static_cast<int>(run.report.epochs.size()) + 1;
  int since_best = 0;
  double best = 0.0;
  long global_step = 0;
  for (int epoch = 1; epoch <= cfg.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    EpochLog log;
    log.epoch = first_epoch + epoch - 1;
    log.phase = "frames";
    ProgressBar bar(run.progress, static_cast<std::size_t>(steps_per_epoch),
                    "frames " + std::to_string(epoch) + "/" + std::to_string(cfg.epochs));
    long steps = 0;  // done this epoch: fewer than steps_per_epoch when interrupted (Ctrl-C)
    for (long step = 0; step < steps_per_epoch; ++step, steps = step) {
      if (cfg.should_stop && cfg.should_stop()) {
        run.report.interrupted = true;
        break;
      }
      auto x = torch::empty({cfg.frame_batch, 1, 3, card.input.crop_h, card.input.crop_w});
      std::vector<float> labels(static_cast<std::size_t>(cfg.frame_batch));
      for (int64_t b = 0; b < cfg.frame_batch; ++b) {
        const std::size_t r = std::uniform_int_distribution<std::size_t>(0, total - 1)(run.rng);
        const auto seq = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
        const FrameRef& f = set.train[seq].frames[r - (seq == 0 ? 0 : cumulative[seq - 1])];
        const int crop_x = cfg.sub_crop ? data::crop_offset(cfg.seed, epoch, seq, max_offset) : max_offset / 2;
        x[b][0].copy_(to_input(run.cache.get(f), card.input, crop_x));
        labels[static_cast<std::size_t>(b)] = f.label / static_cast<float>(card.label_scale);
      }
      auto y = torch::from_blob(labels.data(), {cfg.frame_batch, 1}, torch::kFloat32).clone();
      const double lr = lr_at(cfg, global_step++, total_steps);
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      LstmState none;
      const StepResult r = train_step(net, opt, x, y, none, weights);
      if (!std::isfinite(r.total)) throw std::runtime_error("train: loss became non-finite in frame epoch " + std::to_string(epoch));
      run.step_loss.push_back(r.total);
      log.train_loss += r.total, log.train_mse += r.mse, log.lr = lr;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char extra[96];
      std::snprintf(extra, sizeof extra, "loss %.5f  %.0f frames/s", r.total,
                    static_cast<double>((step + 1) * cfg.frame_batch) / secs);
      bar.update(static_cast<std::size_t>(step + 1), extra);
    }
    const double train_secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!run.report.interrupted) steps = steps_per_epoch;
    log.train_loss /= double(std::max(1L, steps)), log.train_mse /= double(std::max(1L, steps));
    log.frames_per_s = static_cast<double>(steps * cfg.frame_batch) / train_secs;
    const Validation v = validate_epoch(net, card, set, run.cache, cfg.val_max_frames, run.dt_s);
    log.val_mae = v.mae, log.val_accel_mae = v.accel_mae;
    log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char extra[128];
    std::snprintf(extra, sizeof extra, "loss %.5f  val MAE %.4f %s  %.0f frames/s", log.train_loss, log.val_mae,
                  run.speed ? "kph" : "1/m", log.frames_per_s);
    bar.finish(extra);
    run.report.epochs.push_back(log);
    card.metrics = {{"epoch", log.epoch}, {run.speed ? "val_speed_mae_kph" : "val_curvature_mae_1pm", log.val_mae},
                    {"train_frames_per_s", log.frames_per_s}};
    if (run.speed) card.metrics["val_accel_mae_mps2"] = log.val_accel_mae;
    save_model(out + ".last", net, card);
    bool stop = false;
    if (epoch == 1 || log.val_mae < best) {
      best = log.val_mae, since_best = 0;
      run.report.best_val_mae = log.val_mae, run.report.best_epoch = log.epoch;
      save_model(out, net, card);
    } else if (++since_best >= cfg.patience) {
      run.report.early_stopped = stop = true;
      run.progress << "early stop: no validation improvement for " << cfg.patience << " epochs\n";
    }
    write_train_log(out, run.report.epochs, run.step_loss, run.speed);
    if (stop || run.report.interrupted) break;
  }
}

// fc2 features of one sequence at one crop offset, [n, F].
torch::Tensor sequence_features(SpeedNet& net, const ModelCard& card, FrameCache& cache, const TrainSequence& seq,
                                int crop_x) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> chunks;
  constexpr std::size_t kChunk = 64;
  for (std::size_t start = 0; start < seq.frames.size(); start += kChunk) {
    const std::size_t len = std::min(kChunk, seq.frames.size() - start);
    auto x = torch::empty({static_cast<int64_t>(len), 3, card.input.crop_h, card.input.crop_w});
    for (std::size_t k = 0; k < len; ++k)
      x[static_cast<int64_t>(k)].copy_(to_input(cache.get(seq.frames[start + k]), card.input, crop_x));
    chunks.push_back(net->features(x));
  }
  return torch::cat(chunks);
}

torch::Tensor sequence_labels(const TrainSequence& seq, double scale) {
  std::vector<float> v;
  for (const auto& f : seq.frames) v.push_back(f.label / static_cast<float>(scale));
  return torch::from_blob(v.data(), {static_cast<int64_t>(v.size())}, torch::kFloat32).clone();
}

// Phase 2: the LSTM head on frozen per-frame features.
void head_phase(Run& run, Net& net, ModelCard& card, const LossWeights& weights) {
  const TrainConfig& cfg = run.cfg;
  SpeedNet& sn = net.speed();
  sn->eval();
  for (auto& p : sn->frame_parameters()) p.set_requires_grad(false);
  const int max_offset = card.input.frame_w - card.input.crop_w;

  // Feature sequences: crop_copies offsets per training sequence; validation at the centre.
  const auto t_feat = std::chrono::steady_clock::now();
  std::vector<torch::Tensor> feats, labels;
  std::vector<std::size_t> lengths;
  const int copies = cfg.sub_crop ? cfg.crop_copies : 1;
  {
    ProgressBar bar(run.progress, run.set.train.size(), "features");
    for (std::size_t s = 0; s < run.set.train.size(); ++s) {
      for (int k = 0; k < copies; ++k) {
        const int crop_x = cfg.sub_crop ? data::crop_offset(cfg.seed, 1000 + k, s, max_offset) : max_offset / 2;
        feats.push_back(sequence_features(sn, card, run.cache, run.set.train[s], crop_x));
        labels.push_back(sequence_labels(run.set.train[s], card.label_scale));
        lengths.push_back(run.set.train[s].frames.size());
      }
      bar.update(s + 1, "");
    }
    bar.finish("");
  }
  std::vector<torch::Tensor> val_feats;
  std::vector<std::vector<double>> val_labels;
  std::size_t val_used = 0;
  for (const auto& seq : run.set.val) {
    if (cfg.val_max_frames > 0 && val_used >= static_cast<std::size_t>(cfg.val_max_frames)) break;
    val_feats.push_back(sequence_features(sn, card, run.cache, seq, centre_crop_x(card.input)));
    val_labels.emplace_back();
    for (const auto& f : seq.frames) val_labels.back().push_back(f.label);
    val_used += seq.frames.size();
  }
  run.progress << "features: " << feats.size() << " training and " << val_feats.size() << " validation sequences in "
               << std::chrono::duration<double>(std::chrono::steady_clock::now() - t_feat).count() << " s\n";

  const WindowSampler sampler(lengths, static_cast<std::size_t>(cfg.window), static_cast<std::size_t>(cfg.burn_in));
  if (sampler.empty())
    throw std::invalid_argument("train: no training sequence has window + burn-in = " + std::to_string(sampler.length()) + " frames");
  const auto T = static_cast<int64_t>(sampler.length());
  torch::optim::Adam opt(sn->head_parameters(), torch::optim::AdamOptions(cfg.head_lr));
  TrainConfig sched = cfg;
  sched.lr = cfg.head_lr;
  const long per_round = std::max<long>(1, cfg.head_steps / cfg.head_rounds);
  long global_step = 0;
  double best = 0.0;
  for (int round = 1; round <= cfg.head_rounds; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    EpochLog log;
    log.epoch = static_cast<int>(run.report.epochs.size()) + 1;
    log.phase = "head";
    ProgressBar bar(run.progress, static_cast<std::size_t>(per_round),
                    "head " + std::to_string(round) + "/" + std::to_string(cfg.head_rounds));
    sn->train();
    long steps = per_round;
    for (long step = 0; step < per_round; ++step) {
      if (cfg.should_stop && cfg.should_stop()) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      std::vector<torch::Tensor> xs, ys, ms;
      for (int b = 0; b < cfg.batch; ++b) {
        const Window w = sampler.draw(run.rng);
        xs.push_back(feats[w.seq].narrow(0, static_cast<int64_t>(w.first), T));
        ys.push_back(labels[w.seq].narrow(0, static_cast<int64_t>(w.first), T));
        auto m = torch::zeros({T});
        m.narrow(0, T - static_cast<int64_t>(w.counted), static_cast<int64_t>(w.counted)).fill_(1.0F);
        ms.push_back(m);
      }
      auto x = torch::stack(xs), y = torch::stack(ys), mask = torch::stack(ms);
      const double lr = lr_at(sched, global_step++, per_round * cfg.head_rounds);
      for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
      opt.zero_grad();
      auto pred = sn->head(x).first;
      LossTerms loss = speed_loss(pred, y, *sn, weights, mask);
      loss.total.backward();
      opt.step();
      const double total = loss.total.item<double>();
      if (!std::isfinite(total)) throw std::runtime_error("train: loss became non-finite in head round " + std::to_string(round));
      run.step_loss.push_back(total);
      log.train_loss += total, log.train_mse += loss.mse.item<double>(), log.train_lp += loss.lp.item<double>(), log.lr = lr;
      char extra[64];
      std::snprintf(extra, sizeof extra, "loss %.5f", total);
      bar.update(static_cast<std::size_t>(step + 1), extra);
    }
    const double done = double(std::max(1L, steps));
    log.train_loss /= done, log.train_mse /= done, log.train_lp /= done;
    // Streaming validation through the head (the features are the frozen per-frame part's).
    sn->eval();
    MaeAccumulator mae, acc;
    {
      torch::NoGradGuard no_grad;
      for (std::size_t i = 0; i < val_feats.size(); ++i) {
        auto y = sn->head(val_feats[i].unsqueeze(0)).first.squeeze(0).contiguous();
        std::vector<double> pred(static_cast<std::size_t>(y.size(0)));
        for (std::size_t k = 0; k < pred.size(); ++k) pred[k] = y[static_cast<int64_t>(k)].item<double>() * card.label_scale;
        for (std::size_t k = 0; k < pred.size(); ++k) mae.add(pred[k] * kMpsToKph, val_labels[i][k] * kMpsToKph);
        auto ap = central_accel(pred, run.dt_s), al = central_accel(val_labels[i], run.dt_s);
        for (std::size_t k = 0; k < ap.size(); ++k) acc.add(ap[k], al[k]);
      }
    }
    log.val_mae = mae.mean(), log.val_accel_mae = acc.mean();
    log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char extra[128];
    std::snprintf(extra, sizeof extra, "loss %.5f  val MAE %.4f kph  accel MAE %.4f m/s^2", log.train_loss, log.val_mae,
                  log.val_accel_mae);
    bar.finish(extra);
    run.report.epochs.push_back(log);
    card.metrics = {{"epoch", log.epoch}, {"head_round", round}, {"val_speed_mae_kph", log.val_mae},
                    {"val_accel_mae_mps2", log.val_accel_mae}};
    save_model(cfg.out + ".last", net, card);
    if (round == 1 || log.val_mae < best) {
      best = log.val_mae;
      run.report.best_val_mae = log.val_mae, run.report.best_epoch = log.epoch;
      save_model(cfg.out, net, card);
    }
    write_train_log(cfg.out, run.report.epochs, run.step_loss, true);
    if (run.report.interrupted) break;
  }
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
  if (!init_from.empty() && arch != "lstm" && arch != "lstm_lp") fail("--init-from is for lstm and lstm_lp");
  if (cache_mb < 0) fail("--cache-mb must be >= 0");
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
  card.training = {{"epochs", cfg.epochs}, {"lr", cfg.lr},
                   {"schedule", cfg.schedule}, {"optimizer", "adam"}, {"lambda_p", weights.lambda_p},
                   {"lambda_reg", weights.lambda_reg}, {"lp_form", "mean_t((dY - dYhat)^2)"},
                   {"val_fraction", cfg.val_fraction}, {"patience", cfg.patience}, {"threads", cfg.threads},
                   {"max_steps_per_epoch", cfg.max_steps_per_epoch},
                   {"augment", {{"zoom_stop", cfg.zoom_stop}, {"zero_cap", cfg.zero_cap},
                                {"sub_crop", cfg.sub_crop}, {"filtering", cfg.filtering}}},
                   {"train_sequences", set.train.size()}, {"val_sequences", set.val.size()},
                   {"train_frames", set.train_frames()}, {"zoom_stop_sequences", set.zoom_stop_sequences},
                   {"dropped_sequences", set.dropped_sequences}, {"dropped_frames", set.dropped_frames}};

  const bool recurrent = is_recurrent(arch);
  card.training["phases"] = recurrent ? (cfg.init_from.empty() ? "frames+head" : "head (init_from)") : "frames";
  card.training["frame_batch"] = cfg.frame_batch;
  if (recurrent)
    card.training.update({{"head_steps", cfg.head_steps}, {"head_lr", cfg.head_lr}, {"batch", cfg.batch},
                          {"window", cfg.window}, {"burn_in", cfg.burn_in}, {"crop_copies", cfg.crop_copies},
                          {"init_from", cfg.init_from}});
  const float bias = speed ? static_cast<float>(mean / card.label_scale) : 0.0F;
  Net net(default_spec(arch), bias);
  card.net = net.spec();  // validation reads the arch from the card
  card.parameter_count = net.parameter_count();
  std::mt19937_64 rng(cfg.seed);
  FrameCache cache(set, static_cast<std::size_t>(cfg.cache_mb) << 20);
  TrainReport report;
  std::vector<double> step_loss;
  Run run{cfg, progress, set, cache, dt_s, speed, report, step_loss, rng};
  progress << "train " << cfg.arch << ": " << set.train.size() << " sequences (" << set.train_frames()
           << " frames, " << set.zoom_stop_sequences << " zoom-stop), " << set.val.size() << " validation; "
           << net.parameter_count() << " parameters; label scale " << card.label_scale << "\n";

  if (!recurrent) {
    frame_phase(run, net, card, cfg.out, {0.0, weights.lambda_reg});
    return report;
  }
  // Per-frame part for the recurrent nets: a vanilla net trained here, or a given one.
  std::string frames_model = cfg.init_from;
  if (frames_model.empty()) {
    Net vanilla(default_spec(Arch::kVanilla), bias);
    ModelCard vcard = card;
    vcard.net = vanilla.spec();
    vcard.parameter_count = vanilla.parameter_count();
    frames_model = cfg.out + ".frames";
    frame_phase(run, vanilla, vcard, frames_model, {0.0, weights.lambda_reg});
    if (report.interrupted) return report;  // OUT.frames holds the per-frame part trained so far
  }
  LoadedModel init = load_model(frames_model);
  if (init.card.net.arch != Arch::kVanilla)
    throw std::invalid_argument("train --init-from: " + frames_model + " is a " + to_string(init.card.net.arch) +
                                " model, expected vanilla");
  copy_frame_part(init.net, net);
  card.input = init.card.input;  // the per-frame part was trained with this normalization and scale
  card.label_scale = init.card.label_scale;
  card.training["frames_model_metrics"] = init.card.metrics;
  head_phase(run, net, card, weights);
  return report;
}

}  // namespace sp::nets
