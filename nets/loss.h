// Training loss  L = MSE + lambda_p * Lp + lambda_reg * L2  (paper, eq. 1-2).
//
//   MSE = mean_{b,t} (Y - Yhat)^2
//   Lp  = mean_{b,t>=1} ((Y(t) - Y(t-1)) - (Yhat(t) - Yhat(t-1)))^2
//   L2  = sum of squares of every weight tensor (biases excluded)
//
// The paper writes Lp = sum [Y(t)-Y(t-1)] - [Yhat(t)-Yhat(t-1)] without a square: summed
// signed differences telescope to (Y(T)-Y(0)) - (Yhat(T)-Yhat(0)), which is unbounded below
// and does not penalize jitter. We square (see docs/nets.md). All terms are on normalized labels.
//
// A mask [B,T] (1 = the frame counts, 0 = burn-in) restricts MSE to the masked frames and Lp to
// pairs whose both frames are masked; an undefined mask counts every frame.
//
// With an ego-speed head (speed_net.h), `ego` adds  lambda_ego * Lego,
//   Lego = mean over the counted frames whose ego label is finite of (ego_label - ego_pred)^2
// (NaN labels: the speed is unknown there, e.g. zoom-stop repeats); without one Lego = 0.
//
// Contract: pred and label are [B,T] of equal shape; T < 2 gives Lp = 0; the result holds each
// term (for logging) and their weighted total.
#pragma once

#include <torch/torch.h>

namespace sp::nets {

struct LossWeights {
  double lambda_p = 0.0;    ///< weight of the temporal-difference penalty
  double lambda_reg = 0.0;  ///< weight decay on weights (not biases)
  double lambda_ego = 0.0;  ///< weight of the ego-speed head's MSE
};

struct LossTerms {
  torch::Tensor total, mse, lp, l2, ego;
};

/// The ego-speed head's output and its labels ([B,T] each, normalized), both undefined when the
/// net has no such head.
struct EgoTarget {
  torch::Tensor pred, label;
};

torch::Tensor temporal_difference_penalty(const torch::Tensor& pred, const torch::Tensor& label,
                                          const torch::Tensor& mask = {});
torch::Tensor weight_l2(torch::nn::Module& module);
torch::Tensor ego_speed_error(const EgoTarget& ego, const torch::Tensor& mask = {});
LossTerms speed_loss(const torch::Tensor& pred, const torch::Tensor& label, torch::nn::Module& module,
                     const LossWeights& w, const torch::Tensor& mask = {}, const EgoTarget& ego = {});

}  // namespace sp::nets
