#include "nets/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sp::nets {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> central_accel(const std::vector<double>& v, double dt_s, double window_s) {
  if (!(dt_s > 0.0) || !(window_s > 0.0)) throw std::invalid_argument("central_accel: dt_s and window_s must be > 0");
  const auto n = static_cast<long>(v.size());
  const long h = std::max(1L, std::lround(window_s / (2.0 * dt_s)));
  std::vector<double> a(v.size(), kNaN);
  for (long k = 0; k < n; ++k) {
    const long lo = std::max(0L, k - h), hi = std::min(n - 1, k + h);
    if (hi > lo) a[static_cast<std::size_t>(k)] = (v[static_cast<std::size_t>(hi)] - v[static_cast<std::size_t>(lo)]) /
                                                  (static_cast<double>(hi - lo) * dt_s);
  }
  return a;
}

std::vector<double> frame_accel(const std::vector<double>& v, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("frame_accel: dt_s must be > 0");
  std::vector<double> a(v.size(), kNaN);
  for (std::size_t k = 1; k < v.size(); ++k) a[k] = (v[k] - v[k - 1]) / dt_s;
  return a;
}

void MaeAccumulator::add(double pred, double label) {
  if (!std::isfinite(pred) || !std::isfinite(label)) return;
  sum_ += std::abs(pred - label);
  ++n_;
}

double MaeAccumulator::mean() const { return n_ == 0 ? kNaN : sum_ / static_cast<double>(n_); }

}  // namespace sp::nets
