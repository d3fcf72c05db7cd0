#include "nets/sequence_predict.h"

#include <algorithm>
#include <tuple>

#include "nets/preprocess.h"

namespace sp::nets {

std::vector<double> predict_frames(Net& net, const ModelCard& card, const std::function<cv::Mat(std::size_t)>& frame,
                                   std::size_t n, int chunk, std::vector<double>* ego) {
  torch::NoGradGuard no_grad;
  net.module()->eval();
  const int crop_x = centre_crop_x(card.input);
  std::vector<double> out;
  out.reserve(n);
  const bool want_ego = ego != nullptr && net.spec().ego_head;
  if (ego != nullptr) ego->clear();
  LstmState state;
  torch::Tensor before;  // the last frame's input, for a motion-input net
  for (std::size_t start = 0; start < n; start += static_cast<std::size_t>(chunk)) {
    const std::size_t len = std::min<std::size_t>(static_cast<std::size_t>(chunk), n - start);
    std::vector<torch::Tensor> xs;
    xs.reserve(len);
    for (std::size_t k = 0; k < len; ++k) xs.push_back(to_input(frame(start + k), card.input, crop_x));
    torch::Tensor frames = torch::stack(xs);
    if (card.net.motion_input) {
      const torch::Tensor last = frames[static_cast<int64_t>(len) - 1];
      frames = with_motion(frames, before, card.input);
      before = last;
    }
    const torch::Tensor x = frames.unsqueeze(0);
    torch::Tensor y;
    if (want_ego) {
      SpeedOut o = net.speed()->forward_out(x, state);
      y = o.speed, state = o.state;
      const auto e = o.ego.squeeze(0).contiguous();
      for (std::size_t k = 0; k < len; ++k) ego->push_back(e[static_cast<int64_t>(k)].item<double>() * card.label_scale);
    } else {
      std::tie(y, state) = net.forward(x, state);
    }
    auto acc = y.squeeze(0).contiguous();
    for (std::size_t k = 0; k < len; ++k) out.push_back(acc[static_cast<int64_t>(k)].item<double>() * card.label_scale);
  }
  return out;
}

}  // namespace sp::nets
