// Length-weighted draws of training windows over sequences, for the recurrent phases of
// nets/trainer.h. Both samplers pick a sequence with probability proportional to the number of
// window starts it offers and a start uniformly in it, from the caller's seeded engine.
//
//   WindowSampler (temporal head): windows of burn_in + window frames from a zero state; the
//     last `window` frames count in the loss, the burn-in ones only warm the state up. A window
//     that would begin before its sequence does starts at frame 0 and counts every frame (a
//     zero state is then the true state). Sequences shorter than burn_in + window are skipped.
//   BurnInSampler (end to end): `window` counted frames starting at frame `start`, preceded by
//     burn = min(burn_in, start) burn-in frames; the state before the burn-in is zero. A window
//     with start < burn_in therefore sees the sequence from its first frame and the state it
//     reaches is exact. Sequences shorter than `window` are skipped.
//
// Contract: draw() requires !empty(); results lie inside their sequence.
#pragma once

#include <cstddef>
#include <random>
#include <vector>

namespace sp::nets {

/// Frames [first, first + length) of sequence `seq`; the last `counted` count.
struct Window {
  std::size_t seq = 0, first = 0, counted = 0;
};

class WindowSampler {
 public:
  WindowSampler(const std::vector<std::size_t>& lengths, std::size_t window, std::size_t burn_in);
  [[nodiscard]] bool empty() const { return seqs_.empty(); }
  [[nodiscard]] std::size_t length() const { return window_ + burn_; }
  Window draw(std::mt19937_64& rng) const;

 private:
  std::size_t window_, burn_, starts_ = 0;
  std::vector<std::size_t> seqs_, lengths_, cumulative_;
};

/// Counted frames [start, start + window) of sequence `seq`, burn-in frames [start - burn, start).
struct BurnInWindow {
  std::size_t seq = 0, start = 0, burn = 0;
};

class BurnInSampler {
 public:
  BurnInSampler(const std::vector<std::size_t>& lengths, std::size_t window, std::size_t burn_in);
  [[nodiscard]] bool empty() const { return seqs_.empty(); }
  [[nodiscard]] std::size_t window() const { return window_; }
  BurnInWindow draw(std::mt19937_64& rng) const;

 private:
  std::size_t window_, burn_, starts_ = 0;
  std::vector<std::size_t> seqs_, cumulative_;
};

}  // namespace sp::nets
