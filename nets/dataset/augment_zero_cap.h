// Augmentation 2, zero-speed cap: long waits (a closed barrier, a stopped lead car) would
// otherwise flood the data with identical 0-speed frames. Every run of consecutive stopped
// frames (speed_mps < stopped_mps) is cut to its first max_frames frames.
#pragma once

#include <vector>

#include "nets/dataset/augment_config.h"
#include "nets/dataset/sequence.h"

namespace sp::data {

/// Indices of the frames kept, in order (all of them when the cap is disabled).
std::vector<std::size_t> zero_cap_keep(const std::vector<FrameLabel>& labels, const ZeroCapConfig& cfg);

/// The sequence with only the kept frames; frame indices are renumbered from 0, t_s is kept.
Sequence cap_zero_speed(const Sequence& seq, const ZeroCapConfig& cfg);

/// `seq` restricted to `keep` (frames renumbered); shared by the cap and the frame filter.
Sequence select_frames(const Sequence& seq, const std::vector<std::size_t>& keep);

}  // namespace sp::data
