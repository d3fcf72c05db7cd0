#include "nets/dataset/augment_crop.h"

#include <stdexcept>
#include <string>

#include "nets/dataset/seed_mix.h"

namespace sp::data {

int crop_offset(std::uint64_t seed, int epoch, std::size_t seq, int max_offset_px) {
  if (max_offset_px < 0) throw std::invalid_argument("crop_offset: max_offset_px < 0");
  const std::uint64_t h = mix3(seed, static_cast<std::uint64_t>(epoch), seq);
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
