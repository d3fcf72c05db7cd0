#include "controllers/pid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sp::ctl {

std::string PidGains::validate() const {
  if (!std::isfinite(kp) || kp < 0) return "kp must be finite and >= 0";
  if (!std::isfinite(ki) || ki < 0) return "ki must be finite and >= 0";
  if (!std::isfinite(kd) || kd < 0) return "kd must be finite and >= 0";
  if (!std::isfinite(derivative_tau_s) || derivative_tau_s < 0)
    return "derivative_tau_s must be finite and >= 0";
  if (!std::isfinite(integral_limit) || integral_limit <= 0)
    return "integral_limit must be finite and > 0";
  if (anti_windup == AntiWindup::kBackCalculation &&
      (!std::isfinite(back_calculation_gain_1ps) || back_calculation_gain_1ps <= 0))
    return "back_calculation_gain_1ps must be finite and > 0";
  return {};
}

PidTerms pid_update(const PidGains& gains, const GainScale& scale, PidState& state, double setpoint,
                    double measurement, double dt_s, double out_min, double out_max) {
  assert(dt_s > 0 && std::isfinite(setpoint) && std::isfinite(measurement));
  assert(out_min <= out_max);

  const double error = setpoint - measurement;

  if (state.has_prev) {
    const double raw_rate = (measurement - state.prev_measurement) / dt_s;
    const double alpha = dt_s / (gains.derivative_tau_s + dt_s);  // backward-Euler low-pass
    state.measurement_rate_f += alpha * (raw_rate - state.measurement_rate_f);
  }
  state.prev_measurement = measurement;
  state.has_prev = true;

  PidTerms t;
  t.p = scale.kp * gains.kp * error;
  t.i = state.integral;
  t.d = -scale.kd * gains.kd * state.measurement_rate_f;
  t.unsaturated = t.p + t.i + t.d;
  t.output = std::clamp(t.unsaturated, out_min, out_max);
  t.saturated = t.output != t.unsaturated;

  const double integrand = scale.ki * gains.ki * error * dt_s;
  switch (gains.anti_windup) {
    case AntiWindup::kConditional: {
      const bool pushing_out =
          (t.unsaturated > out_max && error > 0) || (t.unsaturated < out_min && error < 0);
      if (!pushing_out) state.integral += integrand;
      break;
    }
    case AntiWindup::kBackCalculation:
      state.integral +=
          integrand + gains.back_calculation_gain_1ps * (t.output - t.unsaturated) * dt_s;
      break;
  }
  state.integral = std::clamp(state.integral, -gains.integral_limit, gains.integral_limit);
  return t;
}

}  // namespace sp::ctl
