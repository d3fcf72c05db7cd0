// The training loop behind `speedpilot train`. Torch-free interface.
//
//   Up to three phases, all seeded (torch::manual_seed + std::mt19937_64 for every draw), one
//   file each (the exact draws and losses are in their headers):
//
//   1. frames (nets/phase_frames.h) — the per-frame network learns from independent random
//      frames, MSE + lambda_reg L2. For vanilla and LateralNet this is the whole training. For
//      lstm / lstm_lp it trains the vanilla net (same trunk, fc1, fc2), saved as OUT.frames,
//      whose per-frame part the recurrent net then takes over; with `init_from` a trained
//      vanilla model is taken instead and this phase is skipped.
//   2. temporal head (nets/phase_head.h; lstm, lstm_lp) — the per-frame part is frozen; the
//      LSTM + output layer train by truncated BPTT on its cached fc2 features (windows of
//      burn_in + window frames, the burn-in masked out of the loss), MSE + lambda_p Lp +
//      lambda_reg L2 over `head_steps` steps.
//   3. end to end (nets/phase_e2e.h; lstm, lstm_lp; only with e2e_steps > 0) — trunk and LSTM
//      together by truncated BPTT over short frame windows after a gradient-free burn-in, so the
//      per-frame features can carry motion; starts from the best head (or from `e2e_from`, a
//      trained lstm / lstm_lp model, skipping phases 1 and 2).
//
//   Why not end to end from scratch: 16 consecutive frames are nearly one sample, so a batch of
//   8 windows is ~8 samples; Adam chased the batch mean and the net never left the mean speed
//   (val MAE 6.2 kph after an epoch). Independent frames learn the scene, the cheap feature
//   sequences let the LSTM see long windows and thousands of steps, and the end-to-end phase
//   then fine-tunes both at a small learning rate.
//
//   Data: training_set.h plans the frames; `style` picks one driver style (a mix of styles is
//   refused unless `mix_styles`); the horizontal flip (nets/dataset/augment_flip.h) mirrors a
//   share `flip_probability` of the samples of every phase. Shared helpers: frame_cache.h
//   (decoded frames, sample building), window_sampler.h, train_run.h (schedule, validation).
//
//   Validation streams whole validation sequences (speed MAE kph, accel MAE; LateralNet:
//   curvature MAE). After each epoch / round: checkpoint OUT.last.{pt,json}, OUT.{pt,json}
//   when the validation MAE improved, OUT.log.csv and OUT.train.png; the frame phase stops
//   early after `patience` epochs without improvement. A progress bar with ETA goes to
//   `progress`. Decoded frames stay in a memory cache (cache_mb).
//
//   Data parallel (nets/data_parallel.h, `train --dist`): with dist.world_size = N > 1, N
//   processes train one model over PyTorch's c10d Gloo process group. Every rank builds the same
//   net (rank 0's parameters are broadcast at the start of each phase), reads only its shard of
//   the training sequences (a seeded shuffle dealt round robin: per epoch in the frame phase, once
//   for the head phase whose features it caches, per round end to end), draws its batch from
//   that shard with its own engine, and the gradients are averaged over the ranks (bucketed
//   all-reduce) before every optimizer step, so a step sees N x the batch. Rank 0 alone
//   validates, logs, prints and writes the checkpoints and the model card (which records the
//   world size and the global batches); its early-stop decision is broadcast. A rank that dies
//   or stops answering ends every other rank with std::runtime_error within dist.timeout_s.
//   With world_size 1 nothing of this runs and training is what it was (same draws).
//
//   Checkpoints and resume: after every epoch / round the phase's state (counters, best so far,
//   the report, Adam's moments) goes beside its last model (train_run.h: OUT.last, or
//   OUT.frames.last for the frame phase of a recurrent net). With `resume` a run of the same
//   config skips the phases that ended and continues the one that did not after its last
//   checkpoint; the draws of an epoch / round come from an engine seeded by (seed, phase,
//   epoch, rank), so the resumed run ends with the weights of the uninterrupted one.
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

/// Where a rank stands in a data-parallel run (world_size 1: a single process).
struct DistConfig {
  int rank = 0;
  int world_size = 1;
  std::string master_addr = "127.0.0.1";  ///< TCPStore host (rank 0 serves it)
  int master_port = 29500;
  std::string store_file;                 ///< a FileStore on a shared file system instead of TCP
  bool agent_store = false;               ///< torchrun's agent serves the TCPStore (TORCHELASTIC_USE_AGENT_STORE)
  double timeout_s = 1800.0;              ///< Gloo's timeout: a lost rank ends the others within it
  [[nodiscard]] bool enabled() const { return world_size > 1; }
};

/// The launchers' conventions: RANK and WORLD_SIZE (torchrun, or SLURM_PROCID and SLURM_NTASKS
/// under srun), MASTER_ADDR and MASTER_PORT (default 29500) unless `store_file` is given; where
/// TORCHELASTIC_USE_AGENT_STORE is True (torchrun's static rendezvous) the store at
/// MASTER_ADDR:MASTER_PORT is torchrun's and every rank is its client.
/// `env` looks a variable up (nullptr: unset). Throws std::invalid_argument naming the variable
/// that is missing or malformed.
DistConfig dist_from_env(const std::function<const char*(const char*)>& env, const std::string& store_file,
                         double timeout_s);

struct TrainConfig {
  std::vector<std::string> data_dirs;
  std::string arch = "lstm_lp";   ///< vanilla | lstm | lstm_lp | lateral
  std::string out;                ///< MODEL path stem (MODEL.pt + MODEL.json)
  int epochs = 6;                 ///< frame-phase epochs
  int frame_batch = 32;           ///< frames per frame-phase step
  double lr = 1e-3;               ///< frame-phase Adam learning rate
  std::string init_from;          ///< lstm / lstm_lp: the per-frame part of this vanilla model, or
                                  ///< every weight of a model of the same arch (head phase from its head);
                                  ///< vanilla / lateral: warm start from this model of the same arch
  int head_steps = 3000;          ///< temporal-head steps (lstm, lstm_lp)
  int head_rounds = 6;            ///< validations during the head phase
  double head_lr = 3e-3;          ///< temporal-head Adam learning rate
  int window = 32;                ///< head: frames per window that count in the loss
  int burn_in = 32;               ///< head: state warm-up frames before each window
  /// head: each window starts from the state the LSTM reaches over its sequence's frames before
  /// it (no gradient), the state it has there at inference, instead of a zero state burn_in
  /// frames earlier; burn_in is then unused. End to end: the e2e_burn_in frames start from the
  /// state reached over the frames before them (features cached as the phase begins).
  bool state_from_start = false;
  int batch = 32;                 ///< head: windows per step
  int crop_copies = 2;            ///< head: sub-crop feature copies per training sequence
  int e2e_steps = 0;              ///< end to end: Adam steps (0: the phase is off)
  int e2e_rounds = 3;             ///< end to end: validations
  double e2e_lr = 1e-4;           ///< end to end: Adam learning rate
  int e2e_window = 8;             ///< end to end: frames per window with gradient (and in the loss)
  int e2e_burn_in = 24;           ///< end to end: gradient-free state warm-up frames before each window
  int e2e_batch = 4;              ///< end to end: windows per micro-batch
  int e2e_accum = 2;              ///< end to end: micro-batches per Adam step
  std::string e2e_from;           ///< lstm / lstm_lp model: run only the end-to-end phase from it
  bool flip = true;               ///< horizontal-flip augmentation
  double flip_probability = 0.5;  ///< share of samples mirrored
  std::string style;              ///< driver style to train on ("": the datasets must hold one)
  bool mix_styles = false;        ///< allow several driver styles in one training set
  std::string schedule = "cosine";  ///< cosine | step (halve every third of the run)
  std::uint64_t seed = 1;
  int threads = 2;
  double lambda_p = -1.0;         ///< < 0: the arch default (lstm_lp 5, else 0)
  double lambda_reg = 1e-6;
  /// > 0 (lstm, lstm_lp): the net has an ego-speed head (net_spec.h), its MSE against the speed
  /// now weighted so in the head and end-to-end phases; 0: no such head.
  double ego_weight = 0.0;
  /// SpeedNet: the trunk sees each frame and its difference from the frame before it (six
  /// channels, net_spec.h). Going on (--e2e-from / --init-from) from a net without it widens the
  /// first conv with zero weights for the difference channels, so the run starts as that net.
  bool motion_input = false;
  double val_fraction = 0.15;
  std::vector<std::string> val_data;  ///< validation-only datasets (empty: val_fraction of data_dirs)
  int patience = 3;               ///< epochs without validation improvement before stopping
  int max_steps_per_epoch = 0;    ///< 0: every window once; else a cap (time budget)
  bool zoom_stop = true, zero_cap = true, sub_crop = true, filtering = true;
  int val_max_frames = 3000;      ///< validation subset per epoch (0: all)
  int cache_mb = 8192;            ///< decoded-frame cache budget (0: decode every time)
  std::function<bool()> should_stop;  ///< polled before every step: true ends training early
  DistConfig dist;                    ///< data-parallel rank (world_size 1: off)
  bool resume = false;                ///< continue from the checkpoints of an earlier run of this config
  /// Rank 0, after each checkpoint is committed (phase, epochs / rounds done): tests stop a run
  /// here as a kill would.
  std::function<void(const std::string& phase, int done)> after_checkpoint;

  void validate() const;
  [[nodiscard]] double effective_lambda_p() const;
};

struct EpochLog {
  int epoch = 0;               ///< running index over both phases
  std::string phase = "frames";  ///< "frames", "head" or "e2e"
  double train_loss = 0.0, train_mse = 0.0, train_lp = 0.0;
  double val_mae = 0.0;        ///< kph (speed) or 1/m (lateral)
  double val_accel_mae = 0.0;  ///< m/s^2, 1 s central difference (speed only)
  double lr = 0.0, frames_per_s = 0.0, seconds = 0.0;  ///< e2e: frames/s counts the window frames
};

struct TrainReport {
  std::vector<EpochLog> epochs;
  int best_epoch = 0;
  double best_val_mae = 0.0;
  bool early_stopped = false;
  double e2e_start_val_mae = -1.0;  ///< validation MAE before the first end-to-end step (< 0: no e2e)
  bool interrupted = false;    ///< should_stop ended it (the last epoch was cut short)
};

TrainReport train(const TrainConfig& cfg, std::ostream& progress);

}  // namespace sp::nets
