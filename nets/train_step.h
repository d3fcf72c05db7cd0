// One optimisation step of truncated BPTT: forward a window [B,T,...] from the carried state,
// loss (loss.h), backward, optimizer step; the returned state is detached so the next window
// continues the sequence without back-propagating into this one.
//
// Contract: x [B,T,3,H,W], label [B,T] (normalized); state is read and replaced; gradients are
// zeroed before the backward pass; `mask` [B,T] selects the frames the loss counts (loss.h).
// Deterministic for a fixed seed and thread count.
#pragma once

#include <torch/torch.h>

#include <functional>

#include "nets/loss.h"
#include "nets/net_factory.h"

namespace sp::nets {

struct StepResult {
  double total = 0.0, mse = 0.0, lp = 0.0;
  torch::Tensor pred;  ///< [B,T], detached
};

/// `before_update` (optional) runs between the backward pass and the optimizer step, may rewrite
/// the result's loss figures (data parallel: averaged over the ranks) and returns false to skip
/// the update.
StepResult train_step(Net& net, torch::optim::Optimizer& opt, const torch::Tensor& x, const torch::Tensor& label,
                      LstmState& state, const LossWeights& w, const torch::Tensor& mask = {},
                      const std::function<bool(StepResult&)>& before_update = {});

}  // namespace sp::nets
