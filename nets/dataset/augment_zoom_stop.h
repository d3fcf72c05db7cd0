// Augmentation 1, zoom-stop (paper §3): the recordings never stop closer than the expert's stop
// point, so a network never learns that a very close obstacle means "stand still". Sequences
// that end with a stop behind an obstacle are copied and their last frame appended K times with
// a progressive centre zoom (1.0 -> max_zoom), which mimics creeping closer; those frames are
// labelled 0 (speed_mps = label_speed_mps = target_speed_mps = 0, stop_dist_m = 0).
#pragma once

#include <optional>

#include "nets/dataset/augment_config.h"
#include "nets/dataset/sequence.h"

namespace sp::data {

/// Centre zoom by `factor` (>= 1), same size out (INTER_LINEAR).
cv::Mat centre_zoom(const cv::Mat& img, double factor);

/// A drive sequence that ends at rest behind a barrier, triangle or lead vehicle.
bool qualifies_for_zoom_stop(const SequenceInfo& info);

/// The copy with K zoomed frames appended (kind "zoom_stop"), or nullopt when `seq` does not
/// qualify or the augmentation is disabled. The copy ends at the last frame at rest whose
/// label still names the stop cause (for a barrier: still "closed"), and that frame is the one
/// zoomed. Appended frame k (1..K) has zoom
/// 1 + (max_zoom - 1) * k / K and t_s advancing at `frame_dt_s`.
std::optional<Sequence> make_zoom_stop(const Sequence& seq, const ZoomStopConfig& cfg, double frame_dt_s = 0.05);

}  // namespace sp::data
