#include "nets/dataset/augment_crop.h"

#include <stdexcept>
#include <string>

namespace sp::data {
namespace {

// SplitMix64 (the same finaliser as sp::sim::mix_seed); the dataset library does not link the
// simulator.
std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

int crop_offset(std::uint64_t seed, int epoch, std::size_t seq, int max_offset_px) {
  if (max_offset_px < 0) throw std::invalid_argument("crop_offset: max_offset_px < 0");
  const std::uint64_t h = splitmix(splitmix(splitmix(seed) ^ static_cast<std::uint64_t>(epoch)) ^ seq);
  return static_cast<int>(h % static_cast<std::uint64_t>(max_offset_px + 1));
}

cv::Mat lateral_sub_crop(const cv::Mat& img, int offset_px, int out_width_px) {
  if (out_width_px <= 0 || out_width_px > img.cols || offset_px < 0 || offset_px + out_width_px > img.cols)
    throw std::invalid_argument("lateral_sub_crop: offset " + std::to_string(offset_px) + " + width " +
                                std::to_string(out_width_px) + " outside a " + std::to_string(img.cols) +
                                " px image");
  return img(cv::Rect(offset_px, 0, out_width_px, img.rows));
}

cv::Mat centre_sub_crop(const cv::Mat& img, int out_width_px) {
  return lateral_sub_crop(img, (img.cols - out_width_px) / 2, out_width_px);
}

}  // namespace sp::data
