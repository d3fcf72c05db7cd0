// Weight initialization for the ReLU nets.
//
// LibTorch's default (kaiming_uniform with a = sqrt(5), i.e. Var(w) = 1/(3 fan_in)) shrinks the
// second moment of a ReLU layer's output by 6x per layer. Through SpeedNet's 7 convs and 2 FC
// layers the image signal ends ~3e-4 of its input scale, far below the biases: every frame gave
// the same features and training settled on the mean speed. He initialization (kaiming_normal,
// fan_in, ReLU gain; zero biases) keeps the scale through the stack (He et al., 2015).
//
// Contract: relu_init() re-initializes every Conv2d and Linear inside `module` (recursively);
// head_init() sets one linear output layer to N(0, std) weights and the given bias. Both run
// under NoGradGuard and draw from torch's global generator (seeded by the caller).
#pragma once

#include <torch/torch.h>

namespace sp::nets {

void relu_init(torch::nn::Module& module);
void head_init(torch::nn::Linear& layer, double weight_std, double bias);

}  // namespace sp::nets
