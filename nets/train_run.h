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
// missing or shaped differently in `to`; parameters outside `prefixes` are left alone.
#pragma once

#include <torch/torch.h>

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
  std::mt19937_64& rng;     ///< this rank's draws (the seed itself with one rank)
  DataParallel& dp;
};

/// After a step's backward pass: with several ranks, averages the gradients of `params` and the
/// step's loss figures over them (one bucketed all-reduce) and returns whether any rank asked to
/// stop (`stop`: this one does), in which case no rank applies the step. One rank: false, nothing
/// changed.
bool sync_step(Run& run, const std::vector<torch::Tensor>& params, double& total, double& mse, double& lp, bool stop);

double lr_at(double base, const std::string& schedule, long step, long total);

struct Validation {
  double mae = 0.0, accel_mae = 0.0;
};

Validation validate_stream(Net& net, const ModelCard& card, const TrainingSet& set, FrameCache& cache, int max_frames,
                           double dt_s);

/// Copies the parameters whose names start with one of `prefixes` (all when empty) from `from`.
void copy_parameters(Net& from, Net& to, const std::vector<std::string>& prefixes, const std::string& what);

/// Sets Adam's learning rate on every parameter group.
void set_lr(torch::optim::Adam& opt, double lr);

}  // namespace sp::nets
