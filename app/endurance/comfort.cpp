#include "app/endurance/comfort.h"

#include <algorithm>
#include <cmath>

namespace sp::app {

ButterworthLowPass2::ButterworthLowPass2(double cutoff_hz, double sample_dt_s) {
  const double k = std::tan(3.141592653589793 * cutoff_hz * sample_dt_s);
  const double q = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + q * k + k * k);
  b0_ = k * k * norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (k * k - 1.0) * norm;
  a2_ = (1.0 - q * k + k * k) * norm;
}

double ButterworthLowPass2::step(double x) {
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_;
  x1_ = x;
  y2_ = y1_;
  y1_ = y;
  return y;
}

void ButterworthLowPass2::reset(double x) { x1_ = x2_ = y1_ = y2_ = x; }

ComfortMeter::ComfortMeter(double dt_s, double cutoff_hz) : dt_s_(dt_s), filter_(cutoff_hz, dt_s) {}

void ComfortMeter::add(double accel_mps2, bool counted) {
  if (!std::isfinite(accel_mps2)) return;
  if (!primed_) {
    filter_.reset(accel_mps2);
    last_filtered_ = accel_mps2;
    primed_ = true;
  }
  const double f = filter_.step(accel_mps2);
  const double jerk = (f - last_filtered_) / dt_s_;
  last_filtered_ = f;
  if (!counted) return;
  if (jerk_.count() == 0) min_ = max_ = accel_mps2;
  min_ = std::min(min_, accel_mps2);
  max_ = std::max(max_, accel_mps2);
  max_jerk_ = std::max(max_jerk_, std::abs(jerk));
  jerk_.add(std::abs(jerk));
}

void JerkHistogram::add(double abs_jerk_mps3) {
  add_count(static_cast<std::int64_t>(std::floor(std::abs(abs_jerk_mps3) / kBin_mps3)), 1);
}

void JerkHistogram::add_count(std::int64_t bin, std::uint64_t count) {
  bins_[bin] += count;
  count_ += count;
}

void JerkHistogram::merge(const JerkHistogram& other) {
  for (const auto& [bin, n] : other.bins_) add_count(bin, n);
}

double JerkHistogram::percentile_mps3(double p) const {
  if (count_ == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(std::clamp(p / 100.0, 0.0, 1.0) * static_cast<double>(count_ - 1));
  std::uint64_t seen = 0;
  for (const auto& [bin, n] : bins_) {
    seen += n;
    if (seen > rank) return static_cast<double>(bin + 1) * kBin_mps3;
  }
  return static_cast<double>(bins_.rbegin()->first + 1) * kBin_mps3;
}

void ComfortMeter::clear_figures() {
  jerk_.clear();
  min_ = max_ = max_jerk_ = 0.0;
}

}  // namespace sp::app
