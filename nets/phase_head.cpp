#include "nets/phase_head.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "nets/dataset/augment_crop.h"
#include "nets/dataset/augment_flip.h"
#include "nets/metrics.h"
#include "nets/model_io.h"
#include "nets/preprocess.h"
#include "nets/train_log.h"
#include "nets/window_sampler.h"

namespace sp::nets {

torch::Tensor sequence_features(SpeedNet& net, const ModelCard& card, FrameCache& cache, const TrainSequence& seq,
                                int crop_x, bool flip) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> chunks;
  constexpr std::size_t kChunk = 64;
  for (std::size_t start = 0; start < seq.frames.size(); start += kChunk) {
    const std::size_t len = std::min(kChunk, seq.frames.size() - start);
    chunks.push_back(net->features(cache.inputs(seq, start, len, card, crop_x, flip)));
  }
  return torch::cat(chunks);
}

LstmState states_after(SpeedNet& sn, const std::vector<torch::Tensor>& prefixes, const LstmState& from) {
  torch::NoGradGuard no_grad;
  const auto B = static_cast<int64_t>(prefixes.size());
  auto h = from.defined() ? from.h.clone() : torch::zeros({1, B, sn->spec().temporal});
  auto c = from.defined() ? from.c.clone() : torch::zeros({1, B, sn->spec().temporal});
  for (int64_t b = 0; b < B; ++b) {
    const torch::Tensor& f = prefixes[static_cast<std::size_t>(b)];
    if (!f.defined() || f.size(0) == 0) continue;
    const LstmState s0 = {h.narrow(1, b, 1).clone(), c.narrow(1, b, 1).clone()};
    const LstmState s = sn->head(f.unsqueeze(0), s0).second;
    h.narrow(1, b, 1).copy_(s.h);
    c.narrow(1, b, 1).copy_(s.c);
  }
  return {h, c};
}

namespace {

/// The normalized labels of a sequence: `field` is &FrameRef::label or &FrameRef::ego.
torch::Tensor sequence_labels(const TrainSequence& seq, double scale, float FrameRef::*field = &FrameRef::label) {
  std::vector<float> v;
  for (const auto& f : seq.frames) v.push_back(f.*field / static_cast<float>(scale));
  return torch::from_blob(v.data(), {static_cast<int64_t>(v.size())}, torch::kFloat32).clone();
}

}  // namespace

void head_phase(Run& run, Net& net, ModelCard& card, const LossWeights& weights) {
  const TrainConfig& cfg = run.cfg;
  SpeedNet& sn = net.speed();
  DataParallel& dp = run.dp;
  dp.broadcast(sn->parameters());  // every rank starts from rank 0's parameters
  sn->eval();
  for (auto& p : sn->frame_parameters()) p.set_requires_grad(false);
  const std::vector<torch::Tensor> head_params = sn->head_parameters();
  const int max_offset = card.input.frame_w - card.input.crop_w;
  const double flip_p = cfg.flip ? cfg.flip_probability : 0.0;

  // Feature sequences: crop_copies offsets per training sequence of this rank's shard (one deal
  // for the phase: the features are cached); validation at the centre, on rank 0.
  const std::vector<std::size_t> shard = shard_sequences(run.set.train.size(), cfg.seed, 1000, dp.rank(), dp.world());
  const auto t_feat = std::chrono::steady_clock::now();
  std::vector<torch::Tensor> feats, labels, egos;  // egos: with an ego-speed head only
  const bool ego_head = sn->spec().ego_head;
  std::vector<std::size_t> lengths;
  const int copies = cfg.sub_crop ? cfg.crop_copies : 1;
  {
    ProgressBar bar(run.progress, shard.size(), "features");
    for (std::size_t done = 0; done < shard.size(); ++done) {
      const std::size_t s = shard[done];
      for (int k = 0; k < copies; ++k) {
        const int crop_x = cfg.sub_crop ? data::crop_offset(cfg.seed, 1000 + k, s, max_offset) : max_offset / 2;
        const bool flip = data::flip_drawn(cfg.seed, static_cast<std::uint64_t>(1000 + k), s, flip_p);
        feats.push_back(sequence_features(sn, card, run.cache, run.set.train[s], crop_x, flip));
        labels.push_back(sequence_labels(run.set.train[s], card.label_scale));
        if (ego_head) egos.push_back(sequence_labels(run.set.train[s], card.label_scale, &FrameRef::ego));
        lengths.push_back(run.set.train[s].frames.size());
      }
      bar.update(done + 1, "");
    }
    bar.finish("");
  }
  std::vector<torch::Tensor> val_feats;
  std::vector<std::vector<double>> val_labels;
  std::size_t val_used = 0;
  for (const auto& seq : run.set.val) {
    if (!dp.root()) break;
    if (cfg.val_max_frames > 0 && val_used >= static_cast<std::size_t>(cfg.val_max_frames)) break;
    val_feats.push_back(sequence_features(sn, card, run.cache, seq, centre_crop_x(card.input), false));
    val_labels.emplace_back();
    for (const auto& f : seq.frames) val_labels.back().push_back(f.label);
    val_used += seq.frames.size();
  }
  run.progress << "features: " << feats.size() << " training and " << val_feats.size() << " validation sequences in "
               << std::chrono::duration<double>(std::chrono::steady_clock::now() - t_feat).count() << " s\n";

  // From the start: every frame of a window counts and its state is the one before it (states_after).
  const WindowSampler sampler(lengths, static_cast<std::size_t>(cfg.window),
                              cfg.state_from_start ? 0 : static_cast<std::size_t>(cfg.burn_in));
  if (sampler.empty())
    throw std::invalid_argument("train: no training sequence has window + burn-in = " + std::to_string(sampler.length()) + " frames");
  const auto T = static_cast<int64_t>(sampler.length());
  torch::optim::Adam opt(sn->head_parameters(), torch::optim::AdamOptions(cfg.head_lr));
  const long per_round = std::max<long>(1, cfg.head_steps / cfg.head_rounds);
  long global_step = 0;
  double best = 0.0;
  int start = 1;
  if (const auto s = resume_checkpoint(run, cfg.out + ".last", "head", net, &opt)) {
    if (s->finished) return;
    global_step = s->global_step, best = s->best, start = s->done + 1;
  }
  for (int round = start; round <= cfg.head_rounds; ++round) {
    std::mt19937_64 rng = epoch_engine(run, "head", round);
    const auto t0 = std::chrono::steady_clock::now();
    EpochLog log;
    log.epoch = static_cast<int>(run.report.epochs.size()) + 1;
    log.phase = "head";
    ProgressBar bar(run.progress, static_cast<std::size_t>(per_round),
                    "head " + std::to_string(round) + "/" + std::to_string(cfg.head_rounds));
    sn->train();
    long steps = per_round;  // done this round: fewer when interrupted (Ctrl-C)
    for (long step = 0; step < per_round; ++step) {
      const bool stop = cfg.should_stop && cfg.should_stop();
      if (stop && !dp.enabled()) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      std::vector<torch::Tensor> xs, ys, es, ms, prefixes;
      for (int b = 0; b < cfg.batch; ++b) {
        const Window w = sampler.draw(rng);
        if (cfg.state_from_start) prefixes.push_back(feats[w.seq].narrow(0, 0, static_cast<int64_t>(w.first)));
        xs.push_back(feats[w.seq].narrow(0, static_cast<int64_t>(w.first), T));
        ys.push_back(labels[w.seq].narrow(0, static_cast<int64_t>(w.first), T));
        if (ego_head) es.push_back(egos[w.seq].narrow(0, static_cast<int64_t>(w.first), T));
        auto m = torch::zeros({T});
        m.narrow(0, T - static_cast<int64_t>(w.counted), static_cast<int64_t>(w.counted)).fill_(1.0F);
        ms.push_back(m);
      }
      auto x = torch::stack(xs), y = torch::stack(ys), mask = torch::stack(ms);
      const double lr = lr_at(cfg.head_lr, cfg.schedule, global_step++, per_round * cfg.head_rounds);
      set_lr(opt, lr);
      opt.zero_grad();
      SpeedOut out = sn->head_out(x, cfg.state_from_start ? states_after(sn, prefixes) : LstmState{});
      const EgoTarget ego = ego_head ? EgoTarget{out.ego, torch::stack(es)} : EgoTarget{};
      LossTerms loss = speed_loss(out.speed, y, *sn, weights, mask, ego);
      loss.total.backward();
      double total = loss.total.item<double>(), mse = loss.mse.item<double>(), lp = loss.lp.item<double>();
      if (sync_step(run, head_params, total, mse, lp, stop)) {
        run.report.interrupted = true;
        steps = step;
        break;
      }
      opt.step();
      if (!std::isfinite(total)) throw std::runtime_error("train: loss became non-finite in head round " + std::to_string(round));
      run.step_loss.push_back(total);
      log.train_loss += total, log.train_mse += mse, log.train_lp += lp, log.lr = lr;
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
    if (run.report.interrupted) break;  // after saving nothing new: the best so far stays
    if (!dp.root()) continue;  // rank 0 validated (the others hold no validation features) and writes
    card.metrics = {{"epoch", log.epoch}, {"head_round", round}, {"val_speed_mae_kph", log.val_mae},
                    {"val_accel_mae_mps2", log.val_accel_mae}};
    if (round == 1 || log.val_mae < best) {
      best = log.val_mae;
      run.report.best_val_mae = log.val_mae, run.report.best_epoch = log.epoch;
      save_model(cfg.out, net, card);
    }
    write_train_log(cfg.out, run.report.epochs, run.step_loss, true);
    PhaseState st;
    st.phase = "head", st.done = round, st.finished = round == cfg.head_rounds;
    st.global_step = global_step, st.best = best;
    st.report = run.report, st.step_loss = run.step_loss;
    save_checkpoint(run, cfg.out + ".last", net, card, opt, st);  // last: it commits the round
    if (cfg.after_checkpoint) cfg.after_checkpoint("head", round);
  }
}

}  // namespace sp::nets
