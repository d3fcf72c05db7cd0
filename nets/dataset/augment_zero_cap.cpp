#include "nets/dataset/augment_zero_cap.h"

namespace sp::data {

std::vector<std::size_t> zero_cap_keep(const std::vector<FrameLabel>& labels, const ZeroCapConfig& cfg) {
  std::vector<std::size_t> keep;
  keep.reserve(labels.size());
  int run = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    run = labels[i].speed_mps < cfg.stopped_mps ? run + 1 : 0;
    if (!cfg.enabled || run <= cfg.max_frames) keep.push_back(i);
  }
  return keep;
}

Sequence select_frames(const Sequence& seq, const std::vector<std::size_t>& keep) {
  Sequence out;
  out.info = seq.info;
  for (std::size_t i : keep) {
    if (i < seq.frames.size()) out.frames.push_back(seq.frames[i]);
    FrameLabel l = seq.labels.at(i);
    l.frame = static_cast<int>(out.labels.size());
    out.labels.push_back(l);
  }
  out.info.frames = static_cast<int>(out.labels.size());
  return out;
}

Sequence cap_zero_speed(const Sequence& seq, const ZeroCapConfig& cfg) {
  return select_frames(seq, zero_cap_keep(seq.labels, cfg));
}

}  // namespace sp::data
