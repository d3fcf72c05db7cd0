// Offline metrics shared by eval, training validation and the tests. Torch-free, pure.
//
// Acceleration is derived the same way from label and prediction:
//   central_accel: a[k] = (v[k+h] - v[k-h]) / (2 h dt),  h = round(window_s / (2 dt)),
//                  the window clamped to the sequence at its ends (one-sided there);
//   frame_accel:   a[k] = (v[k] - v[k-1]) / dt  (camera rate), a[0] = NaN.
// MaeAccumulator skips pairs where either side is non-finite.
#pragma once

#include <cstddef>
#include <vector>

namespace sp::nets {

std::vector<double> central_accel(const std::vector<double>& speed_mps, double dt_s, double window_s = 1.0);
std::vector<double> frame_accel(const std::vector<double>& speed_mps, double dt_s);

inline constexpr double kMpsToKph = 3.6;

class MaeAccumulator {
 public:
  void add(double pred, double label);
  [[nodiscard]] std::size_t count() const { return n_; }
  [[nodiscard]] double mean() const;  ///< NaN when empty
  void merge(const MaeAccumulator& o) { sum_ += o.sum_, n_ += o.n_; }

 private:
  double sum_ = 0.0;
  std::size_t n_ = 0;
};

}  // namespace sp::nets
