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

Sample FrameCache::sample(const FrameRef& ref, const InputSpec& input, double label_scale, int crop_x, bool flip,
                          bool speed) {
  const cv::Mat img = get(ref);
  Sample s;
  s.x = to_input(flip ? data::flip_frame(img) : img, input, crop_x);
  s.label = learned_label(ref, speed, flip) / static_cast<float>(label_scale);
  s.ego = ref.ego / static_cast<float>(label_scale);
  return s;
}

}  // namespace sp::nets
