// An in-memory sequence (frames + labels): what the augmentations transform, so that each one
// is testable on small synthetic sequences without touching the disk.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "nets/dataset/dataset.h"
#include "nets/dataset/types.h"

namespace sp::data {

struct Sequence {
  SequenceInfo info;
  std::vector<cv::Mat> frames;      ///< BGR, one per label
  std::vector<FrameLabel> labels;
};

/// Decodes every frame of sequence `seq` of `ds`.
Sequence load_sequence(const Dataset& ds, std::size_t seq);

}  // namespace sp::data
