// SpeedNet: frame sequence -> target speed (normalized by the card's label scale).
//
//   frames [B,T,3,240,300] -> ConvStack (7 convs) -> flatten -> FC -> ReLU -> FC -> ReLU
//     -> LSTM (vanilla: FC -> ReLU, no state) -> FC -> ReLU -> speed [B,T]
//                                             `-> FC -> ego speed now [B,T] (spec.ego_head only)
//
// ReLU follows every layer but the LSTM (paper, section 3); the output ReLU keeps the
// predicted speed >= 0. It is applied in eval mode only: in train mode the output is linear so
// that no sample loses its gradient below zero (labels are >= 0, so the clamp never adds
// error). The output bias starts at `output_bias` (the mean label).
//
// Contract:
//  - forward(x [B,T,C,H,W], state) -> {speed [B,T], state'}; an undefined state means zeros
//    (episode start). Feeding a sequence in pieces with the returned state gives the same
//    outputs as feeding it whole (streaming equals batch-sequence inference).
//  - The vanilla variant ignores and returns an empty state; every frame is independent.
//  - Training callers detach() the state between windows (truncated BPTT).
//  - With spec.ego_head, head_out() / forward_out() also give the ego-speed head's output
//    (normalized by the label scale, linear: an auxiliary training target, never a command);
//    forward() and head() are the same with or without it.
#pragma once

#include <torch/torch.h>

#include <utility>

#include "nets/conv_stack.h"
#include "nets/net_spec.h"

namespace sp::nets {

struct LstmState {
  torch::Tensor h, c;  ///< [1,B,hidden] each; undefined = zeros (start of an episode)
  [[nodiscard]] bool defined() const { return h.defined(); }
  [[nodiscard]] LstmState detach() const;
};

/// Both outputs of the temporal part; `ego` is undefined without an ego-speed head.
struct SpeedOut {
  torch::Tensor speed, ego;  ///< [B,T] each
  LstmState state;
};

class SpeedNetImpl : public torch::nn::Module {
 public:
  explicit SpeedNetImpl(NetSpec spec, float output_bias = 0.5F);

  std::pair<torch::Tensor, LstmState> forward(const torch::Tensor& x, const LstmState& state = {});
  /// The per-frame part: x [N,C,H,W] -> fc2 features [N, fc[1]] (after its ReLU).
  torch::Tensor features(const torch::Tensor& x);
  /// The temporal part: features [B,T,F] -> {speed [B,T], state'}; forward = head(features).
  std::pair<torch::Tensor, LstmState> head(const torch::Tensor& f, const LstmState& state = {});
  /// head() and forward() with the ego-speed head's output too.
  SpeedOut head_out(const torch::Tensor& f, const LstmState& state = {});
  SpeedOut forward_out(const torch::Tensor& x, const LstmState& state = {});
  /// Parameters of the per-frame part (trunk, fc1, fc2) and of the temporal part.
  std::vector<torch::Tensor> frame_parameters();
  std::vector<torch::Tensor> head_parameters();

  [[nodiscard]] const NetSpec& spec() const { return spec_; }
  ConvStack& trunk() { return trunk_; }

 private:
  NetSpec spec_;
  ConvStack trunk_{nullptr};
  torch::nn::Linear fc1_{nullptr}, fc2_{nullptr}, fc_temporal_{nullptr}, out_{nullptr}, ego_{nullptr};
  torch::nn::LSTM lstm_{nullptr};
};
TORCH_MODULE(SpeedNet);

}  // namespace sp::nets
