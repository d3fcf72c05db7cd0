// Pure PID core for one loop: gains and state in small structs, one free update function.
//
// Law (per tick, dt_s > 0):
//   e  = setpoint - measurement
//   P  = s_p * kp * e
//   D  = -s_d * kd * y_dot_f       derivative on measurement (no setpoint kick),
//                                  y_dot_f = first-order low-pass (tau) of dy/dt
//   I  = integral state, stored in output units, so a gain change is bumpless
//   u* = P + I + D,   u = clamp(u*, out_min, out_max)
//   I += s_i * ki * e * dt   [conditional: skipped while u* is clamped and e pushes further out]
//   I += kb * (u - u*) * dt  [back-calculation: bleeds the integral towards the achievable output]
//   I  = clamp(I, -integral_limit, +integral_limit)
// s_p, s_i, s_d are gain scales (1.0 = the fixed gains); the fuzzy scheduler supplies them.
//
// Preconditions (asserted, the caller guards them): dt_s > 0, finite inputs, out_min <= out_max.
#pragma once

#include <string>

namespace sp::ctl {

enum class AntiWindup {
  kConditional,      ///< freeze integration while saturated in the direction of the error
  kBackCalculation,  ///< integrate always, plus tracking term kb * (u - u*)
};

struct PidGains {
  double kp = 1.0;                 ///< proportional gain (output units per error unit)
  double ki = 0.3;                 ///< integral gain (output units per error unit per s)
  double kd = 0.1;                 ///< derivative gain (output units per error unit per 1/s)
  double derivative_tau_s = 0.05;  ///< low-pass time constant of the derivative, >= 0
  double integral_limit = 1.5;     ///< |I| bound, output units, > 0
  AntiWindup anti_windup = AntiWindup::kBackCalculation;
  double back_calculation_gain_1ps = 2.0;  ///< kb (1/s), > 0 when kBackCalculation

  /// Empty when usable, else the first problem found (field name first).
  [[nodiscard]] std::string validate() const;
};

/// Multiplicative scales on kp, ki, kd for one tick; {1,1,1} is the fixed-gain controller.
struct GainScale {
  double kp = 1.0;
  double ki = 1.0;
  double kd = 1.0;
};

struct PidState {
  double integral = 0.0;  ///< I term, output units
  double prev_measurement = 0.0;
  double measurement_rate_f = 0.0;  ///< filtered d(measurement)/dt
  bool has_prev = false;            ///< false until the first update (no derivative on tick 0)
};

struct PidTerms {
  double p = 0.0;
  double i = 0.0;  ///< I used in this tick's output (before the integral update)
  double d = 0.0;
  double unsaturated = 0.0;
  double output = 0.0;     ///< clamped to [out_min, out_max]
  bool saturated = false;  ///< unsaturated was outside the bounds
};

/// One PID tick. Mutates state; returns the terms. See the law at the top of this file.
PidTerms pid_update(const PidGains& gains, const GainScale& scale, PidState& state, double setpoint,
                    double measurement, double dt_s, double out_min, double out_max);

}  // namespace sp::ctl
