// TrainingSet: which frames a training run sees, in which sequences, with which labels — the
// paper's augmentations (nets/dataset/augment_*.h) applied to frame references, so that a
// 20-lap dataset is planned without decoding a single image. Torch-free.
//
// Plan (speed nets):
//   validation = val_fraction of the "drive" sequences (seeded draw), raw: no augmentation;
//   training   = the other drive sequences, then
//     filtering   keep_sequences() drops hidden-cause restarts, inferable_frames() drops the
//                 unexplained restart-acceleration frames;
//     zero cap    zero_cap_keep() cuts long runs of stopped frames;
//     zoom-stop   a qualifying sequence gets a copy with K zoomed repeats of its last frame,
//                 labelled 0 (zoom 1 -> max_zoom, as make_zoom_stop());
//   the sub-crop offset and the flip are not stored: the trainer draws crop_offset(seed, epoch,
//   seq) and flip_drawn(seed, epoch, item) (nets/dataset/augment_flip.h) per sample.
// One expert style: with `style` set only that style's sequences are used (train and
// validation); with it empty the datasets must hold one style, unless `mix_styles` (the paper
// imitates one driver: a mix makes the speed label ambiguous).
// LateralNet: training = drive + "lateral_aug" sequences (zero cap only), validation = drive.
// Validation datasets (`val_dirs`, `train --val-data`): every drive sequence of them (of the
// style) is validation and nothing of the training datasets is held out. Recorded on tracks
// and seeds the training never saw, they rank models by what they do away from the training
// tracks, as the held-out sets do; a random 15 % of the training sequences, validated on its
// first few thousand frames, did not (docs/results.md). Their sequences come round-robin over
// the validation datasets, so a frame budget (`--val-frames`) spreads over every track.
//
// Contract: throws sp::data::DatasetError for an unreadable dataset and std::invalid_argument
// for an invalid AugmentConfig, a style mix that was not asked for, an unknown style, a
// validation dataset that is also a training dataset, or a plan with no training or no
// validation sequence.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "nets/dataset/augment_config.h"
#include "nets/dataset/dataset.h"

namespace sp::nets {

struct FrameRef {
  std::uint32_t dataset = 0, seq = 0, frame = 0;
  float zoom = 1.0F;   ///< centre zoom applied when loading (zoom-stop frames)
  float label = 0.0F;  ///< the learned label, SI (m/s or 1/m)
  float ego = 0.0F;    ///< the measured speed now, m/s (SpeedNet's ego-speed head); NaN where unknown
};

struct TrainSequence {
  std::vector<FrameRef> frames;
  std::string kind;  ///< "drive" | "zoom_stop" | "lateral_aug"
};

struct TrainingSetOptions {
  bool speed = true;             ///< SpeedNet (label_speed_mps) or LateralNet (curvature_1pm)
  data::AugmentConfig augment;   ///< each augmentation's enabled flag switches it
  bool filtering = true;         ///< both rules of augment_filter.h
  double val_fraction = 0.15;
  std::uint64_t seed = 1;
  std::string style;             ///< keep only this driver style ("" = the one style present)
  bool mix_styles = false;       ///< allow several styles in one training set
  std::vector<std::string> val_dirs;  ///< validation-only datasets (empty: the val_fraction split)
};

struct TrainingSet {
  std::vector<data::Dataset> datasets;
  std::vector<TrainSequence> train, val;
  std::size_t dropped_sequences = 0;  ///< by the restart filter
  std::size_t dropped_frames = 0;     ///< by the zero cap and the acceleration filter
  std::size_t zoom_stop_sequences = 0;
  std::vector<std::string> styles;    ///< the driver styles of the drive sequences used, sorted
  std::size_t train_datasets = 0;     ///< datasets[0, train_datasets) train; the rest validate only
  [[nodiscard]] std::size_t train_frames() const;
  [[nodiscard]] std::size_t val_frames() const;
  [[nodiscard]] std::vector<std::string> ids() const;      ///< of the training datasets
  [[nodiscard]] std::vector<std::string> val_ids() const;  ///< of the validation-only datasets
};

TrainingSet build_training_set(const std::vector<std::string>& dirs, const TrainingSetOptions& opt);
/// The label a sample learns: ref.label, negated when mirrored for LateralNet (curvature,
/// data::flip_label()), unchanged for SpeedNet (speed).
[[nodiscard]] inline float learned_label(const FrameRef& ref, bool speed, bool flipped) {
  return flipped && !speed ? -ref.label : ref.label;
}
/// Decodes the frame and applies its zoom: BGR, camera size.
cv::Mat load_frame(const TrainingSet& set, const FrameRef& ref);

}  // namespace sp::nets
