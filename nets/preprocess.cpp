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

}  // namespace sp::nets
