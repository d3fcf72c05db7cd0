// Deterministic random numbers for scenarios and appearance.
//
// std::uniform_real_distribution is implementation-defined, so the same seed may give other
// numbers on another standard library; this wrapper turns mt19937_64's (fully specified) output
// into values itself, so a seed means the same run everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace sp::sim {

/// SplitMix64 finaliser: derives independent stream seeds, e.g. seed_for(run_seed, lap).
constexpr std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b = 0) {
  std::uint64_t z = a + 0x9E3779B97F4A7C15ull * (b + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool bernoulli(double p) { return uniform() < p; }
  int uniform_int(int lo, int hi_inclusive) {
    return lo + static_cast<int>(uniform() * (hi_inclusive - lo + 1));
  }
  /// Standard normal by Box-Muller (both values drawn, one kept: simple and deterministic).
  double normal(double mean = 0.0, double stddev = 1.0) {
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sp::sim
