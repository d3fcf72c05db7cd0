// FrameCache: the decoded training frames a run keeps in memory, and the one function that turns
// a frame reference into a training sample (the same for every phase of nets/trainer.h).
//
//   get(ref)      decoded BGR frame (camera size) with its zoom-stop zoom applied; frames are
//                 kept before the zoom up to a byte budget, beyond it decoded every time. Kept
//                 frames are copied into slabs of 64 MiB allocated as the budget fills (at most
//                 the budget in all), not allocated one by one: per-frame allocations, interleaved
//                 with the decoder's temporaries, held 1.7-2.1x the budget in resident memory
//                 (a --cache-mb 14000 run reached 24 GB and was killed).
//   sample(...)   get(ref) -> mirrored when `flip` (data::flip_frame) -> sub-crop at crop_x ->
//                 normalized tensor [3, crop_h, crop_w] (preprocess.h), and the learned label
//                 divided by label_scale, negated by the flip for LateralNet (curvature) and
//                 unchanged for SpeedNet (speed). Flipping before the crop means a flipped frame
//                 at offset x shows the mirror image of the crop at offset (max - x).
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

struct Sample {
  torch::Tensor x;  ///< [3, crop_h, crop_w]
  float label = 0.0F;  ///< normalized (label / label_scale)
  float ego = 0.0F;    ///< the ego speed now, normalized the same way (ego / label_scale)
};

class FrameCache {
 public:
  FrameCache(const TrainingSet& set, std::size_t budget_bytes) : set_(set), budget_(budget_bytes) {}
  cv::Mat get(const FrameRef& ref);
  Sample sample(const FrameRef& ref, const InputSpec& input, double label_scale, int crop_x, bool flip, bool speed);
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
