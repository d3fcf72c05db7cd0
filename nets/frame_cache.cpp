#include "nets/frame_cache.h"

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
    if (bytes_ + bytes <= budget_) frames_.emplace(key, raw), bytes_ += bytes;
  }
  return ref.zoom > 1.0F ? data::centre_zoom(raw, ref.zoom) : raw;
}

Sample FrameCache::sample(const FrameRef& ref, const InputSpec& input, double label_scale, int crop_x, bool flip,
                          bool speed) {
  const cv::Mat img = get(ref);
  Sample s;
  s.x = to_input(flip ? data::flip_frame(img) : img, input, crop_x);
  s.label = learned_label(ref, speed, flip) / static_cast<float>(label_scale);
  return s;
}

}  // namespace sp::nets
