#include "controllers/speed_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sp::ctl {

SpeedController::SpeedController(SpeedControllerConfig config,
                                 std::optional<FuzzyGainScheduler> scheduler)
    : config_(std::move(config)), scheduler_(std::move(scheduler)) {
  if (auto err = config_.validate(); !err.empty())
    throw std::invalid_argument("SpeedControllerConfig: " + err);
  if (config_.adapt_gains && !scheduler_)
    throw std::invalid_argument("SpeedControllerConfig: adapt_gains needs a fuzzy scheduler");
}

void SpeedController::reset(double accel_mps2) {
  pid_ = PidState{};
  target_rate_ = {};
  cap_rate_ = {};
  last_cmd_mps2_ = std::isfinite(accel_mps2) ? accel_mps2 : 0.0;
}

SpeedOutput SpeedController::held(SpeedFault fault) const {
  SpeedOutput out;
  out.accel_mps2 = last_cmd_mps2_;
  out.fault = fault;
  return out;
}

void SpeedController::LowPassRate::update(double x, double dt_s, double tau_s, double lo, double hi) {
  if (has_prev) rate_f += (dt_s / (tau_s + dt_s)) * (std::clamp((x - prev) / dt_s, lo, hi) - rate_f);
  prev = x;
  has_prev = true;
}

SpeedOutput SpeedController::step(const SpeedInput& in, double dt_s) {
  // ---- guards: nothing below runs on a bad tick, and no state changes ----
  if (std::isnan(dt_s) || dt_s < 0) return held(SpeedFault::kBadDt);
  const bool finite_inputs =
      std::isfinite(in.target_speed_mps) && std::isfinite(in.measured_speed_mps) &&
      std::isfinite(dt_s) &&
      (!in.emergency_min_accel_mps2 || std::isfinite(*in.emergency_min_accel_mps2)) && !std::isnan(in.cap_mps);
  if (!finite_inputs) return held(SpeedFault::kNonFiniteInput);
  if (dt_s == 0) return held(SpeedFault::kNone);

  // ---- envelope: nominal, or lowered by an emergency request ----
  const SpeedControllerConfig& c = config_;
  double lo = c.min_accel_mps2;
  const double hi = c.max_accel_mps2;
  SpeedOutput out;
  if (in.emergency_min_accel_mps2 && *in.emergency_min_accel_mps2 < c.min_accel_mps2) {
    lo = std::max(*in.emergency_min_accel_mps2, c.emergency_min_accel_floor_mps2);
    out.emergency = true;
  }
  // Unwinding from an emergency decel back into the nominal envelope stays on that path.
  if (last_cmd_mps2_ < lo) out.emergency = true;
  const double jerk = out.emergency ? c.emergency_jerk_limit_mps3 : c.jerk_limit_mps3;

  // ---- jerk window intersected with the envelope ----
  double lo_t = std::max(lo, last_cmd_mps2_ - jerk * dt_s);
  double hi_t = std::min(hi, last_cmd_mps2_ + jerk * dt_s);
  if (lo_t > hi_t) lo_t = hi_t = (last_cmd_mps2_ < lo) ? hi_t : lo_t;

  // ---- target-rate feed-forward (low-passed, bounded) ----
  constexpr double kInf = std::numeric_limits<double>::infinity();
  target_rate_.update(in.target_speed_mps, dt_s, c.feedforward_tau_s, -kInf, kInf);
  const double ff = std::clamp(c.feedforward_gain * target_rate_.rate_f, c.min_accel_mps2, c.max_accel_mps2);

  // ---- the cap's rate (approach bound): raw rate clamped to the envelope, then low-passed ----
  if (std::isfinite(in.cap_mps)) {
    cap_rate_.update(in.cap_mps, dt_s, c.feedforward_tau_s, c.min_accel_mps2, c.max_accel_mps2);
  } else {
    cap_rate_ = {};
  }

  // ---- stop request at standstill: brake hold, no integral ----
  const double v = in.measured_speed_mps;
  if (in.target_speed_mps <= c.standstill_speed_mps && v <= c.stop_approach_speed_mps) {
    pid_.integral = 0.0;
    pid_.prev_measurement = v;
    pid_.has_prev = true;
    out.standstill_hold = true;
    out.accel_mps2 = std::clamp(c.standstill_hold_accel_mps2, lo_t, hi_t);
    last_cmd_mps2_ = out.accel_mps2;
    return out;
  }

  // ---- jerk-limited approach to the cap from below (approach_jerk_mps3) ----
  if (c.approach_jerk_mps3 > 0 && std::isfinite(in.cap_mps) && v <= in.cap_mps) {
    const double bound = cap_rate_.rate_f + std::sqrt(2.0 * c.approach_jerk_mps3 * (in.cap_mps - v));
    if (bound < hi_t) {
      hi_t = std::max(bound, lo_t);  // eased off at the jerk limit at most
      out.approach_limited = true;
    }
  }

  // ---- PID with (optionally) fuzzy-scaled gains ----
  const double error = in.target_speed_mps - v;
  if (c.adapt_gains) out.scale = scheduler_->evaluate(error, -pid_.measurement_rate_f);
  out.terms = pid_update(c.gains, out.scale, pid_, in.target_speed_mps, v, dt_s, lo_t - ff, hi_t - ff);
  out.limited = out.terms.saturated;
  out.feedforward_mps2 = ff;
  out.accel_mps2 = std::clamp(out.terms.output + ff, lo_t, hi_t);
  last_cmd_mps2_ = out.accel_mps2;
  return out;
}

}  // namespace sp::ctl
