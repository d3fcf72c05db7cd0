// VisualBackProp (Bojarski et al. 2016, "VisualBackProp: efficient visualization of CNNs"):
// which input pixels the conv trunk responds to.
//
//   a_i  = mean over channels of conv layer i's post-ReLU map         [1,1,h_i,w_i]
//   m    = a_L                                                        (deepest layer)
//   for i = L..1:  m = conv_transpose2d(m, ones(k_i x k_i), stride s_i, output_padding o_i)
//                  (o_i chosen so the result has the size of layer i-1's map, or the input)
//                  m = m * a_{i-1}   (pointwise; skipped after the first layer)
//   mask = (m - min m) / (max m - min m)    (all zero when m is constant)
//
// Contract: maps are the trunk's forward_all() output for one image (batch 1), shallowest
// first, with the matching ConvSpecs; the result is [input_h, input_w] in [0,1]. Throws
// std::invalid_argument when the geometry does not fit (no output_padding in [0, stride)
// reproduces the shallower size), i.e. the maps do not come from those layers.
#pragma once

#include <torch/torch.h>

#include <vector>

#include "nets/conv_stack.h"

namespace sp::nets {

torch::Tensor visual_backprop(const std::vector<torch::Tensor>& maps, const std::vector<ConvSpec>& specs,
                              int input_h, int input_w);
/// Runs the trunk on x [1,3,H,W] (no grad) and returns the [H,W] mask.
torch::Tensor visual_backprop(ConvStack& trunk, const torch::Tensor& x);

}  // namespace sp::nets
