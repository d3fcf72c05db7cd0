// SplitMix64 finaliser (the same as sp::sim::mix_seed): the pure per-(seed, epoch, item) draws of
// the augmentations (sub-crop offset, flip) without a random engine. The dataset library does
// not link the simulator.
#pragma once

#include <cstdint>

namespace sp::data {

[[nodiscard]] inline std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A hash of (seed, a, b), well mixed in every bit.
[[nodiscard]] inline std::uint64_t mix3(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return splitmix(splitmix(splitmix(seed) ^ a) ^ b);
}

}  // namespace sp::data
