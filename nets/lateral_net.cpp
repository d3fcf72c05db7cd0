#include "nets/lateral_net.h"

#include <stdexcept>

#include "nets/init.h"

namespace sp::nets {

LateralNetImpl::LateralNetImpl(NetSpec spec) : spec_(std::move(spec)) {
  spec_.validate();
  if (spec_.arch != Arch::kLateral) throw std::invalid_argument("LateralNet: arch must be lateral");
  trunk_ = register_module("trunk", ConvStack(spec_.input_channels(), spec_.convs, spec_.input_h, spec_.input_w));
  torch::nn::Sequential head;
  int width = trunk_->flat_size();
  for (int hidden : spec_.fc) {
    head->push_back(torch::nn::Linear(width, hidden));
    head->push_back(torch::nn::ReLU());
    width = hidden;
  }
  torch::nn::Linear out(width, 1);
  head->push_back(out);
  head_ = register_module("head", head);
  relu_init(*this);
  head_init(out, /*weight_std=*/0.01, /*bias=*/0.0);
}

torch::Tensor LateralNetImpl::forward(const torch::Tensor& x) {
  if (x.dim() == 5) {
    const int64_t b = x.size(0), t = x.size(1);
    return forward(x.flatten(0, 1)).view({b, t});
  }
  TORCH_CHECK(x.dim() == 4, "LateralNet expects [N,C,H,W] or [B,T,C,H,W], got ", x.sizes());
  return head_->forward(trunk_->forward(x).flatten(1)).squeeze(1);
}

}  // namespace sp::nets
