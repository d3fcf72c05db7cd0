// Comfort figures of a drive: acceleration range and filtered jerk.
//
// Filter (documented in docs/demo.md): the measured longitudinal acceleration goes through a
// 2nd-order Butterworth low-pass at 2 Hz (bilinear transform, prewarped, at the physics rate);
// jerk is the backward difference of the filtered acceleration. Samples taken while the
// supervisor forces an acceleration (emergency brake, minimal-risk stop) or while the system is
// not in longitudinal control are excluded from the figures but still run through the filter
// (so its state stays continuous).
#pragma once

#include <cstdint>
#include <map>

namespace sp::app {

/// |filtered jerk| counted in bins of 0.01 m/s^3: the distribution of a lap, summed exactly over
/// laps (a run's percentile is that of its laps' histograms merged, whichever process drove them).
class JerkHistogram {
 public:
  static constexpr double kBin_mps3 = 0.01;
  void add(double abs_jerk_mps3);
  void add_count(std::int64_t bin, std::uint64_t count);
  void merge(const JerkHistogram& other);
  /// Nearest rank on the sorted samples (rank floor(p/100 * (n - 1)), 0-based), reported as the
  /// upper edge of its bin; 0 when empty.
  [[nodiscard]] double percentile_mps3(double p) const;
  [[nodiscard]] std::uint64_t count() const { return count_; }
  [[nodiscard]] const std::map<std::int64_t, std::uint64_t>& bins() const { return bins_; }
  void clear() { bins_.clear(), count_ = 0; }

 private:
  std::map<std::int64_t, std::uint64_t> bins_;
  std::uint64_t count_ = 0;
};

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
  /// The counted samples' |filtered jerk| (JerkHistogram::percentile_mps3 for a percentile).
  [[nodiscard]] const JerkHistogram& jerk() const { return jerk_; }
  [[nodiscard]] std::uint64_t samples() const { return jerk_.count(); }
  void clear_figures();

 private:
  double dt_s_;
  ButterworthLowPass2 filter_;
  bool primed_ = false;
  double last_filtered_ = 0.0;
  double min_ = 0.0, max_ = 0.0, max_jerk_ = 0.0;
  JerkHistogram jerk_;
};

}  // namespace sp::app
