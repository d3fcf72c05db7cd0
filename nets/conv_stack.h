// ConvStack: the convolutional trunk shared by SpeedNet and LateralNet — a chain of
// Conv2d + ReLU layers described by data (ConvSpec), no padding.
//
// Contract:
//  - forward(x [N,C,H,W]) returns the last post-ReLU feature map;
//    forward_all() returns every layer's post-ReLU map, shallowest first (VisualBackProp needs
//    them); both compute the same thing.
//  - output_shape(h, w) is the exact map size for an h x w input; the constructor throws
//    std::invalid_argument when a layer would shrink the map below 1 x 1.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "nets/net_spec.h"

namespace sp::nets {

class ConvStackImpl : public torch::nn::Module {
 public:
  ConvStackImpl(int in_channels, std::vector<ConvSpec> specs, int input_h, int input_w);

  torch::Tensor forward(torch::Tensor x);
  std::vector<torch::Tensor> forward_all(torch::Tensor x);

  [[nodiscard]] const std::vector<ConvSpec>& specs() const { return specs_; }
  /// Channels x height x width of the last map for the construction-time input size.
  [[nodiscard]] int out_channels() const { return specs_.back().out_channels; }
  [[nodiscard]] int out_h() const { return out_h_; }
  [[nodiscard]] int out_w() const { return out_w_; }
  [[nodiscard]] int flat_size() const { return out_channels() * out_h_ * out_w_; }

 private:
  std::vector<ConvSpec> specs_;
  std::vector<torch::nn::Conv2d> convs_;
  int out_h_ = 0, out_w_ = 0;
};
TORCH_MODULE(ConvStack);

}  // namespace sp::nets
