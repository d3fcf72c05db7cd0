#include "nets/frame_cache.h"

#include <algorithm>

#include "nets/dataset/augment_flip.h"
#include "nets/dataset/augment_zoom_stop.h"
#include "nets/preprocess.h"

namespace sp::nets {

cv::Mat FrameCache::get(const FrameRef& ref) {
  const std::uint64_t key = (std::uint64_t{ref.dataset} << 48) | (std::uint64_t{ref.seq} << 24) | ref.frame;
  cv::Mat raw;
  if (auto it = frames_.find(key); it != frames_.end()) {
    raw = it->second;
  } else {
    raw = set_.datasets.at(ref.dataset).frame(ref.seq, ref.frame);
    const std::size_t bytes = raw.total() * raw.elemSize();
    if (std::uint8_t* at = raw.isContinuous() ? place(bytes) : nullptr) {
      cv::Mat kept(raw.rows, raw.cols, raw.type(), at);
      raw.copyTo(kept);
      frames_.emplace(key, kept), bytes_ += bytes;
      raw = kept;
    }
  }
  return ref.zoom > 1.0F ? data::centre_zoom(raw, ref.zoom) : raw;
}

std::uint8_t* FrameCache::place(std::size_t n) {
  if (slabs_.empty() || slab_used_ + n > slab_size_) {
    const std::size_t size = std::min(std::max(kSlabBytes, n), budget_ - reserved_);
    if (size < n) return nullptr;
    slabs_.push_back(std::make_unique_for_overwrite<std::uint8_t[]>(size));
    reserved_ += size, slab_size_ = size, slab_used_ = 0;
  }
  std::uint8_t* at = slabs_.back().get() + slab_used_;
  slab_used_ += n;
  return at;
}

torch::Tensor FrameCache::inputs(const TrainSequence& seq, std::size_t from, std::size_t n, const ModelCard& card,
                                 int crop_x, bool flip) {
  const bool motion = card.net.motion_input;
  const std::size_t first = motion && from > 0 ? from - 1 : from;  // the frame before the run, if any
  if (n == 0 || from + n > seq.frames.size()) throw std::out_of_range("FrameCache::inputs: frames past the sequence");
  auto x = torch::empty({static_cast<int64_t>(from + n - first), 3, card.input.crop_h, card.input.crop_w});
  for (std::size_t k = first; k < from + n; ++k) {
    const cv::Mat img = get(seq.frames[k]);
    x[static_cast<int64_t>(k - first)].copy_(to_input(flip ? data::flip_frame(img) : img, card.input, crop_x));
  }
  if (!motion) return x;
  const torch::Tensor before = first < from ? x[0] : torch::Tensor();
  return with_motion(x.narrow(0, static_cast<int64_t>(from - first), static_cast<int64_t>(n)), before, card.input);
}

}  // namespace sp::nets
