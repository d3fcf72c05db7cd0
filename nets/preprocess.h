// Input preprocessing, the one place that turns a camera frame into a network input:
//   BGR 320x240 (uint8) -> sub-crop crop_w x crop_h at (crop_x, 0) -> RGB float in [0,1]
//   -> (x - mean) / std per channel -> tensor [3, crop_h, crop_w].
// Inference uses the centred crop (centre_crop_x); training draws the offset from the
// dataset library's crop_offset(seed, epoch, seq).
//
// Contract: to_input() throws std::invalid_argument for an empty frame, a frame that is not
// 8-bit 3-channel frame_w x frame_h, or a crop that leaves the frame.
#pragma once

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include "nets/model_card.h"

namespace sp::nets {

torch::Tensor to_input(const cv::Mat& bgr, const InputSpec& spec, int crop_x);
/// The centred crop offset: (frame_w - crop_w) / 2.
[[nodiscard]] inline int centre_crop_x(const InputSpec& s) { return (s.frame_w - s.crop_w) / 2; }

}  // namespace sp::nets
