#include "nets/window_sampler.h"

#include <algorithm>

namespace sp::nets {

WindowSampler::WindowSampler(const std::vector<std::size_t>& lengths, std::size_t window, std::size_t burn_in)
    : window_(window), burn_(burn_in) {
  for (std::size_t i = 0; i < lengths.size(); ++i)
    if (lengths[i] >= window + burn_in) {
      seqs_.push_back(i), lengths_.push_back(lengths[i]);
      starts_ += lengths[i] - window + 1;
      cumulative_.push_back(starts_);
    }
}

Window WindowSampler::draw(std::mt19937_64& rng) const {
  const std::size_t r = std::uniform_int_distribution<std::size_t>(0, starts_ - 1)(rng);
  const auto u = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), r) - cumulative_.begin());
  const std::size_t start = r - (u == 0 ? 0 : cumulative_[u - 1]);  // first counted frame
  Window w{seqs_[u], 0, length()};
  if (start >= burn_) w.first = start - burn_, w.counted = window_;
  if (w.first + length() > lengths_[u]) w.first = lengths_[u] - length();  // start < burn on a short sequence
  return w;
}

BurnInSampler::BurnInSampler(const std::vector<std::size_t>& lengths, std::size_t window, std::size_t burn_in)
    : window_(window), burn_(burn_in) {
  for (std::size_t i = 0; i < lengths.size(); ++i)
    if (window > 0 && lengths[i] >= window) {
      seqs_.push_back(i);
      starts_ += lengths[i] - window + 1;
      cumulative_.push_back(starts_);
    }
}

BurnInWindow BurnInSampler::draw(std::mt19937_64& rng) const {
  const std::size_t r = std::uniform_int_distribution<std::size_t>(0, starts_ - 1)(rng);
  const auto u = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), r) - cumulative_.begin());
  const std::size_t start = r - (u == 0 ? 0 : cumulative_[u - 1]);
  return {seqs_[u], start, std::min(burn_, start)};
}

}  // namespace sp::nets
