// LateralNet: one frame -> curvature command (normalized by the card's label scale).
//
//   frame [N,3,240,300] -> ConvStack (5 convs) -> flatten -> FC -> ReLU -> FC -> curvature [N]
//
// Smaller than SpeedNet and stateless: steering is a function of the current view. The output
// is signed, so the last layer is linear.
//
// Contract: forward(x [N,C,H,W]) -> [N]; forward also accepts [B,T,C,H,W] and returns [B,T].
#pragma once

#include <torch/torch.h>

#include "nets/conv_stack.h"
#include "nets/net_spec.h"

namespace sp::nets {

class LateralNetImpl : public torch::nn::Module {
 public:
  explicit LateralNetImpl(NetSpec spec);

  torch::Tensor forward(const torch::Tensor& x);

  [[nodiscard]] const NetSpec& spec() const { return spec_; }
  ConvStack& trunk() { return trunk_; }

 private:
  NetSpec spec_;
  ConvStack trunk_{nullptr};
  torch::nn::Sequential head_{nullptr};
};
TORCH_MODULE(LateralNet);

}  // namespace sp::nets
