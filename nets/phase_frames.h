// Training phase 1, independent frames (nets/trainer.h): each step draws cfg.frame_batch frames
// uniformly over the training set (sub-crop offset crop_offset(seed, epoch, seq), mirrored when
// flip_drawn(seed, epoch, step * frame_batch + b)), MSE + lambda_reg L2, Adam with the
// cosine/step schedule, cfg.epochs epochs of train_frames / frame_batch steps (capped by
// max_steps_per_epoch), validated by streaming after every epoch, early stop after `patience`
// epochs without improvement. Writes out.last.{pt,json} every epoch, out.{pt,json} at each
// improvement, the run's log and plot.
//
// Contract: `net` is vanilla or lateral; throws std::runtime_error on a non-finite loss.
#pragma once

#include <string>

#include "nets/loss.h"
#include "nets/train_run.h"

namespace sp::nets {

void frame_phase(Run& run, Net& net, ModelCard card, const std::string& out, const LossWeights& weights);

}  // namespace sp::nets
