// What the phases of nets/trainer.h share: the state of one run (config, data plan, frame cache,
// report, seeded engine), the learning-rate schedule, the streaming validation and the copy of
// parameters from one net into another. Internal to nets/ (torch).
//
//   lr_at(base, schedule, step, total)   cosine: base * (0.05 + 0.95 * (1 + cos(pi f)) / 2);
//                                        step: base * 0.5^floor(3 f), f = step / total
//   sync_step()                          the data-parallel half of a step (nets/data_parallel.h)
//   validate_stream()                    every validation sequence (up to max_frames frames)
//                                        streamed through the whole net as the car sees it
//                                        (centre crop, zero state at frame 0): speed MAE kph
//                                        + 1 s central-difference accel MAE, or curvature MAE
//
// Contract: copy_parameters() throws std::invalid_argument naming the first parameter that is
// missing or shaped differently in `to`; parameters outside `prefixes` are left alone. From a
// net without a motion input into one with it, the first conv's weights fill the frame's
// channels and the difference channels' weights are zero, so `to` computes what `from` did.
#pragma once

#include <torch/torch.h>

#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "nets/data_parallel.h"
#include "nets/frame_cache.h"
#include "nets/model_card.h"
#include "nets/net_factory.h"
#include "nets/trainer.h"
#include "nets/training_set.h"

namespace sp::nets {

struct Run {
  const TrainConfig& cfg;
  std::ostream& progress;
  TrainingSet& set;
  FrameCache& cache;
  double dt_s;
  bool speed;
  TrainReport& report;
  std::vector<double>& step_loss;
  DataParallel& dp;
};

/// Where a phase stands after an epoch / round: what a resumed run continues from. Saved by
/// save_checkpoint() beside the phase's last model (STEM = OUT.last, or OUT.frames.last for the
/// frame phase of a recurrent net) as STEM.optim.pt (the optimizer's state) and
/// STEM.state.json (this, with the weights' digest: written last, it commits the checkpoint).
struct PhaseState {
  std::string phase;          ///< "frames", "head" or "e2e"
  int done = 0;               ///< epochs / rounds completed
  bool finished = false;      ///< the phase ended (all its epochs / rounds, or an early stop)
  long global_step = 0;
  double best = 0.0;          ///< the phase's best validation MAE so far
  int since_best = 0;
  double e2e_start = -1.0;    ///< e2e: the validation MAE before its first step
  std::uint64_t windows = 0;  ///< e2e: windows drawn so far (their mirror draws' index)
  TrainReport report;         ///< the run's report so far (every phase)
  std::vector<double> step_loss;
};

/// Rank 0: writes STEM (save_model), STEM.optim.pt and STEM.state.json, in that order, each
/// atomically. Other ranks: nothing (every rank holds the same weights and optimizer state).
void save_checkpoint(Run& run, const std::string& stem, Net& net, const ModelCard& card, torch::optim::Optimizer& opt,
                     const PhaseState& state);
/// With cfg.resume and a checkpoint of `phase` at STEM: its state, after loading its weights
/// into `net` and its optimizer state into `opt` (every rank reads the files: on several hosts
/// they must see the same ones); else nullopt. Throws ModelError / DatasetError naming the file
/// for a checkpoint that is incomplete (weights digest differs from the state's) or malformed.
std::optional<PhaseState> resume_checkpoint(Run& run, const std::string& stem, const std::string& phase, Net& net,
                                            torch::optim::Optimizer* opt);
/// The phase's state file, if any (no weights loaded): which phases a resumed run skips.
std::optional<PhaseState> read_phase_state(const std::string& stem);

/// The engine of one epoch / round's draws: seeded by (seed, phase, epoch, rank), so a resumed
/// run draws what the uninterrupted one did, on any number of ranks.
std::mt19937_64 epoch_engine(const Run& run, const std::string& phase, int epoch);

/// After a step's backward pass: with several ranks, averages the gradients of `params` and the
/// step's loss figures over them (one bucketed all-reduce) and returns whether any rank asked to
/// stop (`stop`: this one does), in which case no rank applies the step. One rank: false, nothing
/// changed.
bool sync_step(Run& run, const std::vector<torch::Tensor>& params, double& total, double& mse, double& lp, bool stop);

double lr_at(double base, const std::string& schedule, long step, long total);

struct Validation {
  double mae = 0.0, accel_mae = 0.0;
  double ego_mae = -1.0;  ///< kph, of the ego-speed head against the speed now; < 0: no such head
};

Validation validate_stream(Net& net, const ModelCard& card, const TrainingSet& set, FrameCache& cache, int max_frames,
                           double dt_s);

/// Copies the parameters whose names start with one of `prefixes` (all when empty) from `from`.
void copy_parameters(Net& from, Net& to, const std::vector<std::string>& prefixes, const std::string& what);

/// Sets Adam's learning rate on every parameter group.
void set_lr(torch::optim::Adam& opt, double lr);

}  // namespace sp::nets
