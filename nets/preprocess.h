// Input preprocessing, the one place that turns a camera frame into a network input:
//   BGR 320x240 (uint8) -> sub-crop crop_w x crop_h at (crop_x, 0) -> RGB float in [0,1]
//   -> (x - mean) / std per channel -> tensor [3, crop_h, crop_w].
// Inference uses the centred crop (centre_crop_x); training draws the offset from the
// dataset library's crop_offset(seed, epoch, seq).
//
// A motion-input SpeedNet (NetSpec::motion_input) sees each frame followed by its difference
// from the frame before it, both preprocessed alike (same crop, same mirroring):
//   with_motion(frames [n,3,h,w], before [3,h,w], spec) -> [n,6,h,w],
//   x'_t = cat(x_t, (x_t - x_{t-1}) / motion_std)  (InputSpec::motion_std, per channel),
// x_{-1} = before, or x_0 when `before` is undefined (a sequence's first frame: zero difference).
// Every path that feeds such a net (training windows, streaming eval, the runtime predictor)
// goes through this one function.
//
// Contract: to_input() throws std::invalid_argument for an empty frame, a frame that is not
// 8-bit 3-channel frame_w x frame_h, or a crop that leaves the frame.
#pragma once

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include "nets/model_card.h"

namespace sp::nets {

torch::Tensor to_input(const cv::Mat& bgr, const InputSpec& spec, int crop_x);
/// Consecutive frames' inputs [n,3,h,w] and the input of the frame before them (undefined: none)
/// -> the motion input [n,6,h,w]. Throws std::invalid_argument on shapes that do not fit.
torch::Tensor with_motion(const torch::Tensor& frames, const torch::Tensor& before, const InputSpec& spec);
/// The centred crop offset: (frame_w - crop_w) / 2.
[[nodiscard]] inline int centre_crop_x(const InputSpec& s) { return (s.frame_w - s.crop_w) / 2; }

}  // namespace sp::nets
