// The training loop behind `speedpilot train`. Torch-free interface.
//
//   Two phases, both seeded (torch::manual_seed + std::mt19937_64 for every draw):
//
//   1. frames  — the per-frame network learns from independent random frames: each step draws
//      `frame_batch` frames uniformly over the training set (sub-crop offset
//      crop_offset(seed, epoch, seq)), MSE + lambda_reg L2, Adam with the cosine/step schedule,
//      `epochs` epochs of train_frames / frame_batch steps. For vanilla and LateralNet this is
//      the whole training. For lstm / lstm_lp it trains the vanilla net (same trunk, fc1, fc2),
//      saved as OUT.frames, whose per-frame part the recurrent net then takes over; with
//      `init_from` a trained vanilla model is taken instead and this phase is skipped.
//   2. temporal head (lstm, lstm_lp) — the per-frame part is frozen; its fc2 features of every
//      training sequence are computed once (`crop_copies` sub-crop offsets per sequence) and
//      the LSTM + output layer train on them by truncated BPTT: each step draws `batch`
//      windows (a sequence with probability proportional to its length, a start uniformly),
//      `burn_in` frames that only warm the state up (masked out of the loss) then `window`
//      frames that count, from a zero state; a window that would begin before the sequence
//      does starts at frame 0 and counts every frame (a zero state is then the true state).
//      Loss MSE + lambda_p Lp + lambda_reg L2 over `head_steps` steps, validated `head_rounds`
//      times by streaming the validation sequences through the head.
//
//   Why not end to end on frame windows: 16 consecutive frames are nearly one sample, so a
//   batch of 8 windows is ~8 samples; Adam chased the batch mean and the net never left the
//   mean speed (val MAE 6.2 kph after an epoch). Independent frames learn the scene, and the
//   cheap feature sequences let the LSTM see long windows and thousands of steps.
//
//   Validation streams whole validation sequences (speed MAE kph, accel MAE; LateralNet:
//   curvature MAE). After each epoch / round: checkpoint OUT.last.{pt,json}, OUT.{pt,json}
//   when the validation MAE improved, OUT.log.csv and OUT.train.png; the frame phase stops
//   early after `patience` epochs without improvement. A progress bar with ETA goes to
//   `progress`. Decoded frames stay in a memory cache (cache_mb).
//
//   Interruption: should_stop (polled before every step; `train` sets it from SIGINT) ends the
//   step loop; the epoch / round that was running is validated and checkpointed as usual (OUT.last,
//   OUT when it improved, the log), then train() returns with report.interrupted. A recurrent
//   arch interrupted in its frame phase returns after it (OUT.frames holds that part).
//
// Contract: validate() names the first bad field (std::invalid_argument); train() throws
// DatasetError / ModelError / std::invalid_argument for bad inputs before the first step.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace sp::nets {

struct TrainConfig {
  std::vector<std::string> data_dirs;
  std::string arch = "lstm_lp";   ///< vanilla | lstm | lstm_lp | lateral
  std::string out;                ///< MODEL path stem (MODEL.pt + MODEL.json)
  int epochs = 6;                 ///< frame-phase epochs
  int frame_batch = 32;           ///< frames per frame-phase step
  double lr = 1e-3;               ///< frame-phase Adam learning rate
  std::string init_from;          ///< lstm / lstm_lp: take the per-frame part of this vanilla model
  int head_steps = 3000;          ///< temporal-head steps (lstm, lstm_lp)
  int head_rounds = 6;            ///< validations during the head phase
  double head_lr = 3e-3;          ///< temporal-head Adam learning rate
  int window = 32;                ///< head: frames per window that count in the loss
  int burn_in = 32;               ///< head: state warm-up frames before each window
  int batch = 32;                 ///< head: windows per step
  int crop_copies = 2;            ///< head: sub-crop feature copies per training sequence
  std::string schedule = "cosine";  ///< cosine | step (halve every third of the run)
  std::uint64_t seed = 1;
  int threads = 2;
  double lambda_p = -1.0;         ///< < 0: the arch default (lstm_lp 5, else 0)
  double lambda_reg = 1e-6;
  double val_fraction = 0.15;
  int patience = 3;               ///< epochs without validation improvement before stopping
  int max_steps_per_epoch = 0;    ///< 0: every window once; else a cap (time budget)
  bool zoom_stop = true, zero_cap = true, sub_crop = true, filtering = true;
  int val_max_frames = 3000;      ///< validation subset per epoch (0: all)
  int cache_mb = 8192;            ///< decoded-frame cache budget (0: decode every time)
  std::function<bool()> should_stop;  ///< polled before every step: true ends training early

  void validate() const;
  [[nodiscard]] double effective_lambda_p() const;
};

struct EpochLog {
  int epoch = 0;               ///< running index over both phases
  std::string phase = "frames";  ///< "frames" or "head"
  double train_loss = 0.0, train_mse = 0.0, train_lp = 0.0;
  double val_mae = 0.0;        ///< kph (speed) or 1/m (lateral)
  double val_accel_mae = 0.0;  ///< m/s^2, 1 s central difference (speed only)
  double lr = 0.0, frames_per_s = 0.0, seconds = 0.0;
};

struct TrainReport {
  std::vector<EpochLog> epochs;
  int best_epoch = 0;
  double best_val_mae = 0.0;
  bool early_stopped = false;
  bool interrupted = false;    ///< should_stop ended it (the last epoch was cut short)
};

TrainReport train(const TrainConfig& cfg, std::ostream& progress);

}  // namespace sp::nets
