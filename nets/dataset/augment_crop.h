// Augmentation 3, lateral sub-crop (paper §3): 320x240 -> 300x240 at a horizontal offset drawn
// per sequence and per epoch, so the network sees the lane a little off centre. The offset is
// a pure function of (seed, epoch, sequence): constant within a sequence, redrawn every epoch,
// reproducible run to run.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "nets/dataset/augment_config.h"

namespace sp::data {

/// Uniform integer in [0, max_offset_px] (max_offset_px = 20 for 320 -> 300).
int crop_offset(std::uint64_t seed, int epoch, std::size_t seq, int max_offset_px = 20);

/// Columns [offset, offset + out_width) of img (a view; clone to own). Throws on a bad offset.
cv::Mat lateral_sub_crop(const cv::Mat& img, int offset_px, int out_width_px = 300);

/// The centred crop used at inference (offset = (in - out) / 2).
cv::Mat centre_sub_crop(const cv::Mat& img, int out_width_px = 300);

}  // namespace sp::data
