// Augmentation: horizontal flip (docs/augmentation.md). A mirrored frame is a frame of the
// mirror-image track, driven with the mirrored command, so every recorded lap also teaches the
// turns, chicanes and roadside objects of the other hand:
//   image    mirrored about its vertical centre line (column x -> width - 1 - x);
//   labels   the signed lateral quantities change sign — curvature_1pm (LateralNet's label),
//            steer_rad, lateral_m, heading_err_rad, shift_m, yaw_offset_rad;
//            speed, acceleration, the speed label, stop distance and cause, s, time unchanged
//            (SpeedNet's label is the same for the mirrored frame).
// The trainer flips a sample with probability `probability`, drawn by flip_drawn(seed, epoch,
// item): a pure function, so a run is reproducible and no random engine is consumed when the
// flip is off.
//
// Contract: flip_frame() returns a new image (the input is not modified); flip_label() is an
// involution (flipping twice gives the label back exactly).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

#include "nets/dataset/types.h"

namespace sp::data {

cv::Mat flip_frame(const cv::Mat& img);
FrameLabel flip_label(const FrameLabel& label);
/// True with probability `probability` for the item; probability <= 0 never, >= 1 always.
bool flip_drawn(std::uint64_t seed, std::uint64_t epoch, std::uint64_t item, double probability);

}  // namespace sp::data
