// FrameCache: the decoded training frames a run keeps in memory, and the one function that turns
// a frame reference into a training sample (the same for every phase of nets/trainer.h).
//
//   get(ref)      decoded BGR frame (camera size) with its zoom-stop zoom applied; frames are
//                 kept before the zoom up to a byte budget, beyond it decoded every time. Kept
//                 frames are copied into slabs of 64 MiB allocated as the budget fills (at most
//                 the budget in all), not allocated one by one: per-frame allocations, interleaved
//                 with the decoder's temporaries, held 1.7-2.1x the budget in resident memory
//                 (a --cache-mb 14000 run reached 24 GB and was killed).
//   inputs(...)   the network inputs of a run of consecutive frames of one sequence, each
//                 get(ref) -> mirrored when `flip` (data::flip_frame) -> sub-crop at crop_x ->
//                 normalized tensor [3, crop_h, crop_w] (preprocess.h), decoded once; for a
//                 motion-input net (card.net) each is followed by its difference from the frame
//                 before it in the sequence, preprocessed alike (preprocess.h with_motion(); the
//                 sequence's first frame: zero difference). Flipping before the crop means a
//                 flipped frame at offset x shows the mirror image of the crop at offset (max - x).
//                 The label a frame learns is learned_label(ref, speed, flip) / label_scale
//                 (training_set.h): negated by the flip for LateralNet, unchanged for SpeedNet.
//
// Contract: get() throws data::DatasetError for an undecodable frame; not thread-safe.
#pragma once

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "nets/model_card.h"
#include "nets/training_set.h"

namespace sp::nets {

class FrameCache {
 public:
  FrameCache(const TrainingSet& set, std::size_t budget_bytes) : set_(set), budget_(budget_bytes) {}
  cv::Mat get(const FrameRef& ref);
  /// Frames [from, from + n) of `seq` -> [n, card.net.input_channels(), crop_h, crop_w].
  torch::Tensor inputs(const TrainSequence& seq, std::size_t from, std::size_t n, const ModelCard& card, int crop_x,
                       bool flip);
  [[nodiscard]] std::size_t bytes() const { return bytes_; }  ///< of the frames kept
  [[nodiscard]] std::size_t reserved_bytes() const { return reserved_; }  ///< of the slabs, <= the budget

  static constexpr std::size_t kSlabBytes = std::size_t{64} << 20;

 private:
  /// Room for `n` bytes in the current slab or a new one, or nullptr when the budget is spent.
  std::uint8_t* place(std::size_t n);

  const TrainingSet& set_;
  std::size_t budget_, bytes_ = 0, reserved_ = 0, slab_used_ = 0, slab_size_ = 0;
  std::vector<std::unique_ptr<std::uint8_t[]>> slabs_;
  std::unordered_map<std::uint64_t, cv::Mat> frames_;
};

}  // namespace sp::nets
