#include "nets/init.h"

namespace sp::nets {
namespace {

void init_one(torch::nn::Module& m) {
  torch::Tensor w, b;
  if (auto* conv = m.as<torch::nn::Conv2d>()) {
    w = conv->weight, b = conv->bias;
  } else if (auto* lin = m.as<torch::nn::Linear>()) {
    w = lin->weight, b = lin->bias;
  } else {
    return;
  }
  torch::nn::init::kaiming_normal_(w, /*a=*/0.0, torch::kFanIn, torch::kReLU);
  if (b.defined()) b.zero_();
}

}  // namespace

void relu_init(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  init_one(module);
  // include_self = false: this also runs inside constructors, before a shared_ptr owns `module`.
  for (const auto& m : module.modules(/*include_self=*/false)) init_one(*m);
}

void head_init(torch::nn::Linear& layer, double weight_std, double bias) {
  torch::NoGradGuard no_grad;
  layer->weight.normal_(0.0, weight_std);
  layer->bias.fill_(bias);
}

}  // namespace sp::nets
