#include "nets/visual_backprop.h"

#include <stdexcept>
#include <string>

namespace sp::nets {

torch::Tensor visual_backprop(const std::vector<torch::Tensor>& maps, const std::vector<ConvSpec>& specs,
                              int input_h, int input_w) {
  if (maps.empty() || maps.size() != specs.size())
    throw std::invalid_argument("visual_backprop: need one map per conv layer");
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> avg;
  avg.reserve(maps.size());
  for (const auto& m : maps) {
    if (m.dim() != 4 || m.size(0) != 1) throw std::invalid_argument("visual_backprop: maps must be [1,C,h,w]");
    avg.push_back(m.mean(/*dim=*/1, /*keepdim=*/true));
  }
  torch::Tensor m = avg.back();
  for (std::size_t i = maps.size(); i-- > 0;) {
    const int64_t target_h = i > 0 ? avg[i - 1].size(2) : input_h;
    const int64_t target_w = i > 0 ? avg[i - 1].size(3) : input_w;
    const ConvSpec& s = specs[i];
    const int64_t pad_h = target_h - ((m.size(2) - 1) * s.stride + s.kernel);
    const int64_t pad_w = target_w - ((m.size(3) - 1) * s.stride + s.kernel);
    if (pad_h < 0 || pad_h >= s.stride || pad_w < 0 || pad_w >= s.stride)  // output_padding in [0, stride)
      throw std::invalid_argument("visual_backprop: layer " + std::to_string(i) + " cannot up-scale " +
                                  std::to_string(m.size(2)) + "x" + std::to_string(m.size(3)) + " to " +
                                  std::to_string(target_h) + "x" + std::to_string(target_w));
    auto ones = torch::ones({1, 1, s.kernel, s.kernel}, m.options());
    m = torch::conv_transpose2d(m, ones, /*bias=*/{}, /*stride=*/s.stride, /*padding=*/0,
                                /*output_padding=*/torch::IntArrayRef{pad_h, pad_w});
    if (i > 0) m = m * avg[i - 1];
  }
  m = m.squeeze(0).squeeze(0);
  const auto lo = m.min(), hi = m.max();
  const auto range = hi - lo;
  if (range.item<float>() <= 0.0F) return torch::zeros_like(m);
  return (m - lo) / range;
}

torch::Tensor visual_backprop(ConvStack& trunk, const torch::Tensor& x) {
  torch::NoGradGuard no_grad;
  auto maps = trunk->forward_all(x);
  return visual_backprop(maps, trunk->specs(), static_cast<int>(x.size(2)), static_cast<int>(x.size(3)));
}

}  // namespace sp::nets
