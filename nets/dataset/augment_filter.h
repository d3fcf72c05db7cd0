// Augmentation 4, filtering (paper §3): speed cannot always be inferred from one forward 60 deg
// camera. Two rules, both from the labels and the camera geometry (docs/augmentation.md):
//
//  * Hidden-cause restarts. A restart sequence (drive-away after a stop) is dropped when the
//    stop's cause was out of view while the car stood still: the camera, at
//    d = stop_dist + gap(cause) + camera_behind_bumper from the cause, sees it only if
//    d >= min_visible_distance_m(cause): for the barrier the post with the stop sign (lateral
//    offset y) needs atan(y / d) <= hfov/2; for the triangle the ground under it must be above
//    the image's bottom edge (d >= h / tan(vfov/2)); a lead vehicle is always in view.
//  * Restart acceleration frames. In a kept restart sequence the cause leaves the view once the
//    car has driven d - min_visible from rest; from then until the car reaches
//    accel_done_fraction x its planned speed the low labels are unexplained by the image (the
//    paper's "braking at the open barrier"), so those frames are dropped.
#pragma once

#include <vector>

#include "nets/dataset/augment_config.h"
#include "nets/dataset/sequence.h"

namespace sp::data {

/// Camera-to-cause distance below which the cause is out of view (m); 0 for lead_vehicle.
double min_visible_distance_m(const std::string& cause, const FilterConfig& cfg);
/// Camera-to-cause distance when stopped with `stop_dist_m` left to the stop point.
double camera_distance_at_rest_m(const std::string& cause, double stop_dist_m, const FilterConfig& cfg);

/// One entry per sequence (same order as the dataset): false = drop. A sequence is a restart
/// of the one before it; the stop it restarts from is that sequence's last label.
std::vector<bool> keep_sequences(const std::vector<SequenceInfo>& infos,
                                 const std::vector<std::vector<FrameLabel>>& labels, const FilterConfig& cfg);
std::vector<bool> keep_sequences(const Dataset& ds, const FilterConfig& cfg);

/// Frames of `labels` (a restart sequence whose previous stop had `cause`, `stop_dist_m`) kept by
/// the acceleration rule; all frames of a non-restart sequence.
std::vector<std::size_t> inferable_frames(const SequenceInfo& info, const std::vector<FrameLabel>& labels,
                                          const std::string& cause, double stop_dist_m, const FilterConfig& cfg);

}  // namespace sp::data
