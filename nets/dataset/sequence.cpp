#include "nets/dataset/sequence.h"

namespace sp::data {

Sequence load_sequence(const Dataset& ds, std::size_t seq) {
  Sequence s;
  s.info = ds.info(seq);
  s.labels = ds.labels(seq);
  s.frames.reserve(s.labels.size());
  for (std::size_t k = 0; k < s.labels.size(); ++k) s.frames.push_back(ds.frame(seq, k));
  return s;
}

}  // namespace sp::data
