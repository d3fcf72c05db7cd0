#include "controllers/step_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sp::ctl {

StepMetrics step_metrics(const ControlTrace& trace, std::size_t begin, std::size_t end,
                         double initial_mps, double final_mps, double band_mps) {
  assert(begin < end && end <= trace.size());
  StepMetrics m;
  const double direction = final_mps >= initial_mps ? 1.0 : -1.0;
  double sum_sq = 0.0;
  std::size_t last_outside = end;  // index of the last sample outside the band; end = none
  m.min_accel_cmd_mps2 = m.max_accel_cmd_mps2 = trace.accel_cmd_mps2[begin];
  for (std::size_t k = begin; k < end; ++k) {
    const double v = trace.speed_mps[k];
    m.overshoot_mps = std::max(m.overshoot_mps, direction * (v - final_mps));
    const double e = trace.target_mps[k] - v;
    sum_sq += e * e;
    if (std::abs(v - final_mps) > band_mps) last_outside = k;
    m.min_accel_cmd_mps2 = std::min(m.min_accel_cmd_mps2, trace.accel_cmd_mps2[k]);
    m.max_accel_cmd_mps2 = std::max(m.max_accel_cmd_mps2, trace.accel_cmd_mps2[k]);
    if (k > begin) {
      const double dt = trace.t_s[k] - trace.t_s[k - 1];
      if (dt > 0) {
        const double jerk = std::abs(trace.accel_cmd_mps2[k] - trace.accel_cmd_mps2[k - 1]) / dt;
        m.max_jerk_mps3 = std::max(m.max_jerk_mps3, jerk);
      }
    }
  }
  m.final_error_mps = std::abs(final_mps - trace.speed_mps[end - 1]);
  m.rms_error_mps = std::sqrt(sum_sq / static_cast<double>(end - begin));
  if (last_outside == end) {
    m.settling_time_s = 0.0;
  } else if (last_outside + 1 < end) {
    m.settling_time_s = trace.t_s[last_outside + 1] - trace.t_s[begin];
  }
  return m;
}

}  // namespace sp::ctl
