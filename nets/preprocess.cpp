#include "nets/preprocess.h"

#include <opencv2/imgproc.hpp>

#include <stdexcept>
#include <string>

namespace sp::nets {

torch::Tensor to_input(const cv::Mat& bgr, const InputSpec& spec, int crop_x) {
  if (bgr.empty()) throw std::invalid_argument("to_input: empty frame");
  if (bgr.type() != CV_8UC3 || bgr.cols != spec.frame_w || bgr.rows != spec.frame_h)
    throw std::invalid_argument("to_input: expected a " + std::to_string(spec.frame_w) + "x" +
                                std::to_string(spec.frame_h) + " 8-bit BGR frame, got " +
                                std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                                " with " + std::to_string(bgr.channels()) + " channels");
  if (crop_x < 0 || crop_x + spec.crop_w > spec.frame_w || spec.crop_h > spec.frame_h)
    throw std::invalid_argument("to_input: crop offset " + std::to_string(crop_x) + " leaves the frame");
  cv::Mat rgb;
  cv::cvtColor(bgr(cv::Rect(crop_x, 0, spec.crop_w, spec.crop_h)), rgb, cv::COLOR_BGR2RGB);
  auto hwc = torch::from_blob(rgb.data, {spec.crop_h, spec.crop_w, 3}, torch::kUInt8);
  auto mean = torch::tensor({spec.mean[0], spec.mean[1], spec.mean[2]}).view({3, 1, 1});
  auto std = torch::tensor({spec.std[0], spec.std[1], spec.std[2]}).view({3, 1, 1});
  return (hwc.permute({2, 0, 1}).to(torch::kFloat32).div_(255.0F) - mean).div_(std).contiguous();
}

torch::Tensor with_motion(const torch::Tensor& frames, const torch::Tensor& before, const InputSpec& spec) {
  if (frames.dim() != 4 || frames.size(0) < 1 || frames.size(1) != 3)
    throw std::invalid_argument("with_motion: expected frames [n,3,h,w]");
  const torch::Tensor first = before.defined() ? before : frames[0];
  if (first.sizes() != frames[0].sizes()) throw std::invalid_argument("with_motion: the frame before has another shape");
  const torch::Tensor prev = torch::cat({first.unsqueeze(0), frames.narrow(0, 0, frames.size(0) - 1)});
  const auto s = spec.motion_std;
  const torch::Tensor scale = torch::tensor({s[0], s[1], s[2]}).view({1, 3, 1, 1});
  return torch::cat({frames, (frames - prev).div_(scale)}, 1).contiguous();
}

}  // namespace sp::nets
