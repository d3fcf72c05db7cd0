#include "nets/conv_stack.h"

#include <stdexcept>
#include <string>

namespace sp::nets {

ConvStackImpl::ConvStackImpl(int in_channels, std::vector<ConvSpec> specs, int input_h, int input_w)
    : specs_(std::move(specs)) {
  if (specs_.empty()) throw std::invalid_argument("ConvStack: no layers");
  int c = in_channels, h = input_h, w = input_w;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const ConvSpec& s = specs_[i];
    h = (h - s.kernel) / s.stride + 1;
    w = (w - s.kernel) / s.stride + 1;
    if (h < 1 || w < 1)
      throw std::invalid_argument("ConvStack: layer " + std::to_string(i) + " shrinks the map below 1x1");
    convs_.push_back(register_module(
        "conv" + std::to_string(i),
        torch::nn::Conv2d(torch::nn::Conv2dOptions(c, s.out_channels, /*kernel_size=*/s.kernel)
                              .stride(s.stride))));
    c = s.out_channels;
  }
  out_h_ = h;
  out_w_ = w;
}

torch::Tensor ConvStackImpl::forward(torch::Tensor x) {
  for (auto& conv : convs_) x = torch::relu(conv->forward(x));
  return x;
}

std::vector<torch::Tensor> ConvStackImpl::forward_all(torch::Tensor x) {
  std::vector<torch::Tensor> maps;
  maps.reserve(convs_.size());
  for (auto& conv : convs_) {
    x = torch::relu(conv->forward(x));
    maps.push_back(x);
  }
  return maps;
}

}  // namespace sp::nets
