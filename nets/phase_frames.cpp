#include "nets/phase_frames.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "nets/dataset/augment_crop.h"
#include "nets/dataset/augment_flip.h"
#include "nets/model_io.h"
#include "nets/train_log.h"
#include "nets/train_step.h"

namespace sp::nets {

void frame_phase(Run& run, Net& net, ModelCard card, const std::string& out, const LossWeights& weights) {
  const TrainConfig& cfg = run.cfg;
  const TrainingSet& set = run.set;
  DataParallel& dp = run.dp;
  const std::vector<torch::Tensor> params = net.module()->parameters();
  const std::size_t total = set.train_frames();
  // An epoch is one pass over the training frames of all ranks together.
  long steps_per_epoch = std::max<long>(1, static_cast<long>(total) / (static_cast<long>(cfg.frame_batch) * dp.world()));
  if (cfg.max_steps_per_epoch > 0) steps_per_epoch = std::min<long>(steps_per_epoch, cfg.max_steps_per_epoch);
  const long total_steps = steps_per_epoch * cfg.epochs;
  torch::optim::Adam opt(net.module()->parameters(), torch::optim::AdamOptions(cfg.lr));
  const int max_offset = card.input.frame_w - card.input.crop_w;
  int first_epoch = static_cast<int>(run.report.epochs.size()) + 1;
  const double flip_p = cfg.flip ? cfg.flip_probability : 0.0;
  int since_best = 0;
  double best = 0.0;
  long global_step = 0;
  int start = 1;
  if (const auto s = resume_checkpoint(run, out + ".last", "frames", net, &opt)) {
    if (s->finished) return;
    since_best = s->since_best, best = s->best, global_step = s->global_step, start = s->done + 1;
    first_epoch = static_cast<int>(run.report.epochs.size()) - s->done + 1;
  }
  dp.broadcast(params);  // every rank starts from rank 0's parameters
  for (int epoch = start; epoch <= cfg.epochs; ++epoch) {
    std::mt19937_64 rng = epoch_engine(run, "frames", epoch);
    const auto t0 = std::chrono::steady_clock::now();
    EpochLog log;
    log.epoch = first_epoch + epoch - 1;
    log.phase = "frames";
    ProgressBar bar(run.progress, static_cast<std::size_t>(steps_per_epoch),
                    "frames " + std::to_string(epoch) + "/" + std::to_string(cfg.epochs));
    // This rank's sequences this epoch (all of them with one rank) and their frames.
    const std::vector<std::size_t> shard = shard_sequences(set.train.size(), cfg.seed, static_cast<std::uint64_t>(epoch),
                                                           dp.rank(), dp.world());
    std::vector<std::size_t> cumulative;
    std::size_t shard_frames = 0;
    for (std::size_t i : shard) cumulative.push_back(shard_frames += set.train[i].frames.size());
    long steps = steps_per_epoch;  // done this epoch: fewer when interrupted (Ctrl-C)
    for (long step = 0; step < steps_per_epoch; ++step) {
      const bool stop = cfg.should_stop && cfg.should_stop();
      if (stop && !dp.enabled()) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      auto x = torch::empty({cfg.frame_batch, 1, card.net.input_channels(), card.input.crop_h, card.input.crop_w});
      std::vector<float> labels(static_cast<std::size_t>(cfg.frame_batch));
      for (int64_t b = 0; b < cfg.frame_batch; ++b) {
        const std::size_t r = std::uniform_int_distribution<std::size_t>(0, shard_frames - 1)(rng);
        const auto at = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin());
        const std::size_t seq = shard[at];
        const std::size_t k = r - (at == 0 ? 0 : cumulative[at - 1]);
        const FrameRef& f = set.train[seq].frames[k];
        const int crop_x = cfg.sub_crop ? data::crop_offset(cfg.seed, epoch, seq, max_offset) : max_offset / 2;
        // The sample's place in the global batch: (step, rank, b).
        const auto sample = static_cast<std::uint64_t>((step * dp.world() + dp.rank()) * cfg.frame_batch + b);
        const bool flip = data::flip_drawn(cfg.seed, static_cast<std::uint64_t>(epoch), sample, flip_p);
        x[b][0].copy_(run.cache.inputs(set.train[seq], k, 1, card, crop_x, flip)[0]);
        labels[static_cast<std::size_t>(b)] = learned_label(f, run.speed, flip) / static_cast<float>(card.label_scale);
      }
      auto y = torch::from_blob(labels.data(), {cfg.frame_batch, 1}, torch::kFloat32).clone();
      const double lr = lr_at(cfg.lr, cfg.schedule, global_step++, total_steps);
      set_lr(opt, lr);
      LstmState none;
      bool any_stop = false;
      const StepResult r = train_step(net, opt, x, y, none, weights, {}, [&](StepResult& s) {
        any_stop = sync_step(run, params, s.total, s.mse, s.lp, stop);
        return !any_stop;
      });
      if (any_stop) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      if (!std::isfinite(r.total)) throw std::runtime_error("train: loss became non-finite in frame epoch " + std::to_string(epoch));
      run.step_loss.push_back(r.total);
      log.train_loss += r.total, log.train_mse += r.mse, log.lr = lr;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char extra[96];
      std::snprintf(extra, sizeof extra, "loss %.5f  %.0f frames/s", r.total,
                    static_cast<double>((step + 1) * cfg.frame_batch * dp.world()) / secs);
      bar.update(static_cast<std::size_t>(step + 1), extra);
    }
    const double train_secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log.train_loss /= double(std::max(1L, steps)), log.train_mse /= double(std::max(1L, steps));
    log.frames_per_s = static_cast<double>(steps * cfg.frame_batch * dp.world()) / train_secs;  // all ranks
    const Validation v = dp.root() ? validate_stream(net, card, set, run.cache, cfg.val_max_frames, run.dt_s) : Validation{};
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
    bool stop = false;
    if (dp.root()) {  // rank 0 validates, decides and writes; the others follow its decision
      if (epoch == 1 || log.val_mae < best) {
        best = log.val_mae, since_best = 0;
        run.report.best_val_mae = log.val_mae, run.report.best_epoch = log.epoch;
        save_model(out, net, card);
      } else if (++since_best >= cfg.patience) {
        stop = run.report.early_stopped = true;
        run.progress << "early stop: no validation improvement for " << cfg.patience << " epochs\n";
      }
      write_train_log(out, run.report.epochs, run.step_loss, run.speed);
      PhaseState st;
      st.phase = "frames", st.done = epoch, st.finished = stop || epoch == cfg.epochs;
      st.global_step = global_step, st.best = best, st.since_best = since_best;
      st.report = run.report, st.step_loss = run.step_loss;
      save_checkpoint(run, out + ".last", net, card, opt, st);  // last: it commits the epoch
      if (cfg.after_checkpoint) cfg.after_checkpoint("frames", epoch);
    }
    if (dp.broadcast_flag(stop)) run.report.early_stopped = stop = true;
    if (stop || run.report.interrupted) break;
  }
}

}  // namespace sp::nets
