#include "nets/phase_e2e.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "nets/dataset/augment_flip.h"
#include "nets/model_io.h"
#include "nets/phase_head.h"
#include "nets/preprocess.h"
#include "nets/train_log.h"
#include "nets/window_sampler.h"

namespace sp::nets {
namespace {

struct MicroBatch {
  torch::Tensor x, y;  ///< window inputs [B,W,C,H,W], normalized labels [B,W]
  torch::Tensor ego;   ///< normalized ego speeds [B,W] (NaN: unknown)
  LstmState state;     ///< after each window's burn-in, [1,B,hidden]
  std::size_t burn_frames = 0;
};

// prefix_feats: empty, or (state from the start) the phase's cached features of every training
// sequence, which give the state before each window's burn-in.
MicroBatch draw_micro_batch(Run& run, std::mt19937_64& rng, SpeedNet& sn, const ModelCard& card, const BurnInSampler& sampler,
                            const std::vector<std::size_t>& shard, std::uint64_t first_window,
                            const std::vector<torch::Tensor>& prefix_feats) {
  const TrainConfig& cfg = run.cfg;
  const int max_offset = card.input.frame_w - card.input.crop_w;
  const double flip_p = cfg.flip ? cfg.flip_probability : 0.0;
  const auto B = static_cast<int64_t>(cfg.e2e_batch), W = static_cast<int64_t>(sampler.window());
  MicroBatch mb;
  const int64_t C = card.net.input_channels();
  mb.x = torch::empty({B, W, C, card.input.crop_h, card.input.crop_w});
  mb.y = torch::empty({B, W});
  mb.ego = torch::empty({B, W});
  std::vector<BurnInWindow> windows;
  std::vector<torch::Tensor> burns;  // each window's burn-in inputs, [burn,C,H,W]
  const auto scale = static_cast<float>(card.label_scale);
  for (int64_t b = 0; b < B; ++b) {
    const BurnInWindow w = sampler.draw(rng);
    const int crop_x = cfg.sub_crop ? std::uniform_int_distribution<int>(0, max_offset)(rng) : max_offset / 2;
    const bool flip = data::flip_drawn(cfg.seed, 3000, first_window + static_cast<std::uint64_t>(b), flip_p);
    const TrainSequence& seq = run.set.train[shard[w.seq]];
    // Burn-in and window are consecutive frames: one pass preprocesses both.
    const torch::Tensor x = run.cache.inputs(seq, w.start - w.burn, w.burn + static_cast<std::size_t>(W), card, crop_x, flip);
    mb.x[b].copy_(x.narrow(0, static_cast<int64_t>(w.burn), W));
    if (w.burn > 0) burns.push_back(x.narrow(0, 0, static_cast<int64_t>(w.burn)));
    for (int64_t k = 0; k < W; ++k) {
      const FrameRef& f = seq.frames[w.start + static_cast<std::size_t>(k)];
      mb.y[b][k] = learned_label(f, true, flip) / scale;
      mb.ego[b][k] = f.ego / scale;
    }
    windows.push_back({shard[w.seq], w.start, w.burn});
    mb.burn_frames += w.burn;
  }
  // Burn-in: no gradient, one trunk call over every burn-in frame, the LSTM per window.
  std::vector<int64_t> counts;
  for (const auto& w : windows) counts.push_back(static_cast<int64_t>(w.burn));
  const torch::Tensor xb = burns.empty() ? torch::Tensor() : torch::cat(burns);
  LstmState from;
  if (!prefix_feats.empty()) {
    std::vector<torch::Tensor> prefixes;
    for (const auto& w : windows)
      prefixes.push_back(prefix_feats[w.seq].narrow(0, 0, static_cast<int64_t>(w.start - w.burn)));
    from = states_after(sn, prefixes);
  }
  mb.state = burn_in_state(sn, xb, counts, from);
  return mb;
}

}  // namespace

LstmState burn_in_state(SpeedNet& sn, const torch::Tensor& burn, const std::vector<int64_t>& counts,
                        const LstmState& from) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> prefixes(counts.size());  // undefined: no burn-in, the state stands
  if (burn.defined() && burn.size(0) > 0) {
    const torch::Tensor f = sn->features(burn);  // one trunk call over every window's burn-in
    int64_t at = 0;
    for (std::size_t b = 0; b < counts.size(); ++b) {
      if (counts[b] > 0) prefixes[b] = f.narrow(0, at, counts[b]);
      at += counts[b];
    }
  }
  return states_after(sn, prefixes, from);
}

LossTerms e2e_backward(Net& net, const torch::Tensor& x, const torch::Tensor& y, const LstmState& state,
                       const LossWeights& weights, int accum, const torch::Tensor& ego) {
  SpeedOut out = net.speed()->forward_out(x, state.detach());
  const EgoTarget target = out.ego.defined() ? EgoTarget{out.ego, ego} : EgoTarget{};
  LossTerms loss = speed_loss(out.speed, y, *net.module(), weights, {}, target);
  (loss.total / static_cast<double>(accum)).backward();
  return loss;
}

void e2e_phase(Run& run, Net& net, ModelCard& card, const LossWeights& weights) {
  const TrainConfig& cfg = run.cfg;
  SpeedNet& sn = net.speed();
  DataParallel& dp = run.dp;
  for (auto& p : sn->parameters()) p.set_requires_grad(true);
  const std::vector<torch::Tensor> params = sn->parameters();
  // This rank's sequences in round r (all of them with one rank) and the sampler over them.
  const auto sampler_for = [&](int round, std::vector<std::size_t>& shard) {
    shard = shard_sequences(run.set.train.size(), cfg.seed, 3000 + static_cast<std::uint64_t>(round), dp.rank(), dp.world());
    std::vector<std::size_t> lengths;
    for (std::size_t i : shard) lengths.push_back(run.set.train[i].frames.size());
    BurnInSampler s(lengths, static_cast<std::size_t>(cfg.e2e_window), static_cast<std::size_t>(cfg.e2e_burn_in));
    if (s.empty())
      throw std::invalid_argument("train: no training sequence" + std::string(dp.enabled() ? " of this rank's shard" : "") +
                                  " has --e2e-window = " + std::to_string(cfg.e2e_window) + " frames");
    return s;
  };
  std::vector<std::size_t> shard;
  (void)sampler_for(1, shard);  // refuse before the first validation
  // State from the start: the features of every training sequence (centre crop, not mirrored)
  // with the per-frame part as the phase begins carry each window's state up to its burn-in,
  // which then runs through the current net as without it.
  std::vector<torch::Tensor> prefix_feats;
  if (cfg.state_from_start) {
    sn->eval();
    ProgressBar bar(run.progress, run.set.train.size(), "prefix features");
    for (std::size_t i = 0; i < run.set.train.size(); ++i) {
      prefix_feats.push_back(sequence_features(sn, card, run.cache, run.set.train[i], centre_crop_x(card.input), false));
      bar.update(i + 1, "");
    }
    bar.finish("");
  }

  torch::optim::Adam opt(sn->parameters(), torch::optim::AdamOptions(cfg.e2e_lr));
  long global_step = 0;
  std::uint64_t window_index = 0;
  int first_round = 1;
  Validation start;
  double best = 0.0;
  if (const auto s = resume_checkpoint(run, cfg.out + ".last", "e2e", net, &opt)) {
    if (s->finished) return;
    global_step = s->global_step, window_index = s->windows, first_round = s->done + 1, start.mae = s->e2e_start;
    best = s->best;
  } else {
    start = dp.root() ? validate_stream(net, card, run.set, run.cache, cfg.val_max_frames, run.dt_s) : Validation{};
    run.report.e2e_start_val_mae = start.mae;
    run.progress << "end to end: start from validation MAE " << start.mae << " kph, accel MAE " << start.accel_mae
                 << " m/s^2";
    if (start.ego_mae >= 0.0) run.progress << ", ego-speed head MAE " << start.ego_mae << " kph";
    run.progress << "\n";
    if (run.report.epochs.empty() && dp.root()) {  // --e2e-from: cfg.out starts as the given model, on this run's card
      run.report.best_val_mae = start.mae, run.report.best_epoch = 0;
      card.metrics = {{"epoch", 0}, {"val_speed_mae_kph", start.mae}, {"val_accel_mae_mps2", start.accel_mae}};
      save_model(cfg.out, net, card);
    }
    best = start.mae;
  }
  dp.broadcast(params);  // every rank starts from rank 0's parameters

  const long per_round = std::max<long>(1, cfg.e2e_steps / cfg.e2e_rounds);
  const long total_steps = per_round * cfg.e2e_rounds;
  const double counted_per_step = static_cast<double>(cfg.e2e_batch) * cfg.e2e_window * cfg.e2e_accum * dp.world();  // all ranks
  for (int round = first_round; round <= cfg.e2e_rounds; ++round) {
    std::mt19937_64 rng = epoch_engine(run, "e2e", round);
    const auto t0 = std::chrono::steady_clock::now();
    EpochLog log;
    log.epoch = static_cast<int>(run.report.epochs.size()) + 1;
    log.phase = "e2e";
    ProgressBar bar(run.progress, static_cast<std::size_t>(per_round),
                    "e2e " + std::to_string(round) + "/" + std::to_string(cfg.e2e_rounds));
    const BurnInSampler sampler = sampler_for(round, shard);
    std::size_t burn_frames = 0;
    long steps = per_round;  // done this round: fewer when interrupted (Ctrl-C)
    for (long step = 0; step < per_round; ++step) {
      const bool stop = cfg.should_stop && cfg.should_stop();
      if (stop && !dp.enabled()) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      const double lr = lr_at(cfg.e2e_lr, cfg.schedule, global_step++, total_steps);
      set_lr(opt, lr);
      sn->train();
      opt.zero_grad();
      double total = 0.0, mse = 0.0, lp = 0.0;
      for (int a = 0; a < cfg.e2e_accum; ++a) {
        // The windows' place among all ranks' windows of this micro-batch: (step, a, rank, b).
        MicroBatch mb = draw_micro_batch(run, rng, sn, card, sampler, shard,
                                         window_index + static_cast<std::uint64_t>(dp.rank() * cfg.e2e_batch), prefix_feats);
        window_index += static_cast<std::uint64_t>(cfg.e2e_batch * dp.world());
        burn_frames += mb.burn_frames;
        const LossTerms loss = e2e_backward(net, mb.x, mb.y, mb.state, weights, cfg.e2e_accum, mb.ego);
        total += loss.total.item<double>() / cfg.e2e_accum;
        mse += loss.mse.item<double>() / cfg.e2e_accum;
        lp += loss.lp.item<double>() / cfg.e2e_accum;
      }
      if (sync_step(run, params, total, mse, lp, stop)) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      opt.step();
      if (!std::isfinite(total)) throw std::runtime_error("train: loss became non-finite in e2e round " + std::to_string(round));
      run.step_loss.push_back(total);
      log.train_loss += total, log.train_mse += mse, log.train_lp += lp, log.lr = lr;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char extra[96];
      std::snprintf(extra, sizeof extra, "loss %.5f  %.0f frames/s", total,
                    static_cast<double>(step + 1) * counted_per_step / secs);
      bar.update(static_cast<std::size_t>(step + 1), extra);
    }
    const double train_secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double done = double(std::max(1L, steps));
    log.train_loss /= done, log.train_mse /= done, log.train_lp /= done;
    log.frames_per_s = static_cast<double>(steps) * counted_per_step / train_secs;  // counted frames
    const Validation v = dp.root() ? validate_stream(net, card, run.set, run.cache, cfg.val_max_frames, run.dt_s) : Validation{};
    log.val_mae = v.mae, log.val_accel_mae = v.accel_mae;
    log.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char ego_text[48] = "";
    if (v.ego_mae >= 0.0) std::snprintf(ego_text, sizeof ego_text, "  ego MAE %.3f kph", v.ego_mae);
    char extra[208];
    std::snprintf(extra, sizeof extra, "loss %.5f  val MAE %.4f kph  accel MAE %.4f m/s^2%s  %.1f frames/s (+%zu burn-in)",
                  log.train_loss, log.val_mae, log.val_accel_mae, ego_text, log.frames_per_s, burn_frames);
    bar.finish(extra);
    run.report.epochs.push_back(log);
    if (run.report.interrupted) break;  // after saving nothing new: the best so far stays
    if (!dp.root()) continue;  // rank 0 validates and writes
    card.metrics = {{"epoch", log.epoch}, {"e2e_round", round}, {"val_speed_mae_kph", log.val_mae},
                    {"val_accel_mae_mps2", log.val_accel_mae}, {"e2e_start_val_speed_mae_kph", start.mae},
                    {"train_frames_per_s", log.frames_per_s}};
    if (v.ego_mae >= 0.0) card.metrics["val_ego_speed_mae_kph"] = v.ego_mae;
    if (start.ego_mae >= 0.0) card.metrics["e2e_start_val_ego_speed_mae_kph"] = start.ego_mae;
    if (log.val_mae < best) {
      best = log.val_mae;
      run.report.best_val_mae = log.val_mae, run.report.best_epoch = log.epoch;
      save_model(cfg.out, net, card);
    }
    write_train_log(cfg.out, run.report.epochs, run.step_loss, true);
    PhaseState st;
    st.phase = "e2e", st.done = round, st.finished = round == cfg.e2e_rounds;
    st.global_step = global_step, st.best = best, st.e2e_start = start.mae, st.windows = window_index;
    st.report = run.report, st.step_loss = run.step_loss;
    save_checkpoint(run, cfg.out + ".last", net, card, opt, st);  // last: it commits the round
    if (cfg.after_checkpoint) cfg.after_checkpoint("e2e", round);
  }
}

}  // namespace sp::nets
