// Switches and parameters of the paper's data / label augmentations (§3), one block per
// augmentation; each is documented with its picture in docs/augmentation.md.
#pragma once

#include <cstdint>
#include <string>

namespace sp::data {

struct ZoomStopConfig {
  bool enabled = true;
  int frames = 20;              ///< K: copies of the last frame appended
  double max_zoom = 1.6;        ///< centre zoom of the last appended frame
  double stopped_mps = 0.1;     ///< the zoomed frame: the last one at rest with the cause binding
};

struct ZeroCapConfig {
  bool enabled = true;
  int max_frames = 10;          ///< M: longest run of stopped frames kept
  double stopped_mps = 0.1;     ///< a frame is "stopped" below this measured speed
};

struct SubCropConfig {
  bool enabled = true;
  int out_width_px = 300;       ///< 320 -> 300; the offset is in [0, in_width - out_width]
  std::uint64_t seed = 1;
};

/// Horizontal flip (augment_flip.h): image mirrored, signed lateral labels negated.
struct FlipConfig {
  bool enabled = true;
  double probability = 0.5;     ///< share of samples (frames, windows) that are mirrored
};

/// Camera and scene geometry used to decide whether a stop's cause is still in view.
struct FilterConfig {
  bool drop_hidden_restarts = true;
  bool drop_uninferable_frames = true;
  double hfov_deg = 60.0;
  double vfov_deg = 46.8;              ///< 320x240 with 60 deg horizontal
  double camera_height_m = 1.3;
  double camera_behind_bumper_m = 1.65;
  double barrier_gap_m = 3.0;          ///< stop point before the arm
  double barrier_post_lateral_m = 2.4; ///< post + stop sign, from the lane centre
  double triangle_gap_m = 4.3;          ///< stop point before the triangle (4 m + its 0.3 m offset)
  double lead_gap_m = 5.0;
  double accel_done_fraction = 0.9;    ///< restart acceleration ends at this share of target
};

struct AugmentConfig {
  ZoomStopConfig zoom_stop;
  ZeroCapConfig zero_cap;
  SubCropConfig sub_crop;
  FlipConfig flip;
  FilterConfig filter;
  bool use_lateral_aug = true;  ///< train LateralNet on the recorded lateral_aug sequences

  /// Empty when usable, else the first problem, naming the field.
  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::data
