// The training loop behind `speedpilot train`. Torch-free interface.
//
//   sequences (training_set.h) are walked by `batch` lanes; each step feeds every lane the next
//   `window` frames of its sequence (truncated BPTT: the LSTM state is carried from window to
//   window of one sequence, detached, and zeroed when a lane starts a new sequence). Sequences
//   start at offset (n mod window) so their final (stop) frames are always used.
//   Adam, cosine or step schedule, seeded (torch::manual_seed + our own std::mt19937_64 for the
//   sequence order), sub-crop offset crop_offset(seed, epoch, seq) per sequence and epoch.
//   After each epoch: streaming validation (speed MAE kph, accel MAE; LateralNet: curvature
//   MAE), checkpoint OUT.last.{pt,json}, OUT.{pt,json} when the validation MAE improved, a CSV
//   row in OUT.log.csv and the plot OUT.train.png; early stop after `patience` epochs without
//   improvement. A progress bar with ETA goes to `progress`.
//
// Contract: validate() names the first bad field (std::invalid_argument); train() throws
// DatasetError / ModelError / std::invalid_argument for bad inputs before the first step.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace sp::nets {

struct TrainConfig {
  std::vector<std::string> data_dirs;
  std::string arch = "lstm_lp";   ///< vanilla | lstm | lstm_lp | lateral
  std::string out;                ///< MODEL path stem (MODEL.pt + MODEL.json)
  int epochs = 6;
  int window = 16;                ///< frames per BPTT window
  int batch = 8;                  ///< lanes (sequences in parallel)
  double lr = 1e-3;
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

  void validate() const;
  [[nodiscard]] double effective_lambda_p() const;
};

struct EpochLog {
  int epoch = 0;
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
};

TrainReport train(const TrainConfig& cfg, std::ostream& progress);

}  // namespace sp::nets
