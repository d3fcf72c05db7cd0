#include "nets/dataset/augment_flip.h"

#include <opencv2/core.hpp>

#include "nets/dataset/seed_mix.h"

namespace sp::data {

cv::Mat flip_frame(const cv::Mat& img) {
  cv::Mat out;
  cv::flip(img, out, /*flipCode=*/1);  // around the vertical axis
  return out;
}

FrameLabel flip_label(const FrameLabel& label) {
  FrameLabel l = label;
  l.curvature_1pm = -l.curvature_1pm;
  l.steer_rad = -l.steer_rad;
  l.lateral_m = -l.lateral_m;
  l.heading_err_rad = -l.heading_err_rad;
  l.shift_m = -l.shift_m;
  l.yaw_offset_rad = -l.yaw_offset_rad;
  return l;
}

bool flip_drawn(std::uint64_t seed, std::uint64_t epoch, std::uint64_t item, double probability) {
  if (!(probability > 0.0)) return false;
  if (probability >= 1.0) return true;
  // 53 uniform bits -> [0, 1).
  const double u = static_cast<double>(mix3(seed ^ 0xF11Bull, epoch, item) >> 11) * 0x1.0p-53;
  return u < probability;
}

}  // namespace sp::data
