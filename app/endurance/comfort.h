// Comfort figures of a drive: acceleration range and filtered jerk.
//
// Filter (documented in docs/demo.md): the measured longitudinal acceleration goes through a
// 2nd-order Butterworth low-pass at 2 Hz (bilinear transform, prewarped, at the physics rate);
// jerk is the backward difference of the filtered acceleration. Samples taken while the
// supervisor forces an acceleration (emergency brake, minimal-risk stop) or while the system is
// not in longitudinal control are excluded from the figures but still run through the filter
// (so its state stays continuous).
#pragma once

#include <vector>

namespace sp::app {

class ButterworthLowPass2 {
 public:
  ButterworthLowPass2(double cutoff_hz, double sample_dt_s);
  double step(double x);
  void reset(double x);

 private:
  double b0_, b1_, b2_, a1_, a2_;
  double x1_ = 0, x2_ = 0, y1_ = 0, y2_ = 0;
};

class ComfortMeter {
 public:
  explicit ComfortMeter(double dt_s, double cutoff_hz = 2.0);
  /// One physics tick. `counted`: system in longitudinal control and no forced acceleration.
  void add(double accel_mps2, bool counted);

  [[nodiscard]] double min_accel_mps2() const { return min_; }
  [[nodiscard]] double max_accel_mps2() const { return max_; }
  [[nodiscard]] double max_abs_jerk_mps3() const { return max_jerk_; }
  /// p-th percentile (0..100) of |filtered jerk| over the counted samples (0 if none).
  [[nodiscard]] double jerk_percentile_mps3(double p) const;
  [[nodiscard]] std::size_t samples() const { return jerks_.size(); }
  void clear_figures();

 private:
  double dt_s_;
  ButterworthLowPass2 filter_;
  bool primed_ = false;
  double last_filtered_ = 0.0;
  double min_ = 0.0, max_ = 0.0, max_jerk_ = 0.0;
  std::vector<double> jerks_;
};

}  // namespace sp::app
