// Longitudinal controller: target speed -> acceleration command, every physics tick.
//
// Pipeline per tick: guards -> envelope (nominal or emergency) -> jerk window -> cap approach
// bound -> PID whose gains are scaled by the fuzzy scheduler (or fixed, the baseline) -> command.
//
// Contract:
//  - The command always lies in [lo, hi] of the active envelope and moves at most
//    jerk * dt per tick. Nominal envelope [min_accel, max_accel] with jerk_limit; an
//    emergency request lowers lo (down to the config floor) and uses emergency_jerk_limit,
//    also while the command unwinds back into the nominal envelope afterwards.
//  - The jerk window is part of the PID's output clamp, so anti-windup sees it.
//  - dt_s == 0: returns the last command, no fault. dt_s < 0 or NaN: returns the last command,
//    fault kBadDt. Non-finite speed/target/emergency input or a NaN cap: returns the last command, fault
//    kNonFiniteInput. State is left untouched in all three cases. Never throws in step().
//  - Feed-forward (feedforward_gain > 0): ff = gain * low-passed d(target)/dt, clamped to the
//    nominal envelope; the PID runs inside [lo - ff, hi - ff] so that anti-windup sees the
//    sum, and the command is PID + ff. A target step gives a bounded kick, not an impulse.
//  - Approach (approach_jerk_mps3 > 0): below a finite cap the window's top is at most
//    d(cap)/dt + sqrt(2 * approach_jerk * (cap - speed)), never below the jerk window's bottom.
//  - Stop request (target <= standstill_speed) near standstill (speed <= stop_approach_speed):
//    ramps to the brake-hold command and clears the integral, so the car does not creep.
//  - Construction throws std::invalid_argument for an invalid config, or when adapt_gains is
//    set without a scheduler.
#pragma once

#include <limits>
#include <optional>

#include "controllers/fuzzy_gain_scheduler.h"
#include "controllers/pid.h"
#include "controllers/speed_controller_config.h"

namespace sp::ctl {

struct SpeedInput {
  double target_speed_mps = 0.0;
  double measured_speed_mps = 0.0;
  /// Supervisor request to brake harder than min_accel_mps2 (m/s^2, negative); clamped to
  /// emergency_min_accel_floor_mps2. Empty, or not below min_accel_mps2: nominal envelope.
  std::optional<double> emergency_min_accel_mps2;
  /// The supervisor's speed cap, the ceiling of target_speed_mps (m/s, +inf: none). Only the
  /// approach bound reads it (approach_jerk_mps3); NaN is a non-finite input.
  double cap_mps = std::numeric_limits<double>::infinity();
};

enum class SpeedFault {
  kNone,
  kNonFiniteInput,  ///< a NaN/Inf input this tick; last command held
  kBadDt,           ///< dt_s < 0 or NaN this tick; last command held
};

struct SpeedOutput {
  double accel_mps2 = 0.0;  ///< the command to actuate
  SpeedFault fault = SpeedFault::kNone;
  bool emergency = false;  ///< emergency envelope / jerk in force this tick
  bool limited = false;    ///< the PID output was clipped by envelope or jerk window
  bool standstill_hold = false;
  bool approach_limited = false;  ///< the cap-approach bound lowered the window this tick
  PidTerms terms{};   ///< diagnostics: this tick's P, I, D
  double feedforward_mps2 = 0.0;  ///< diagnostics: this tick's target-rate feed-forward
  GainScale scale{};  ///< diagnostics: this tick's gain scales
};

class SpeedController {
 public:
  explicit SpeedController(SpeedControllerConfig config,
                           std::optional<FuzzyGainScheduler> scheduler = std::nullopt);

  SpeedOutput step(const SpeedInput& in, double dt_s);

  /// Forget the loop state; the next command starts from accel_mps2 (e.g. on engage).
  void reset(double accel_mps2 = 0.0);

  [[nodiscard]] double last_command_mps2() const { return last_cmd_mps2_; }
  [[nodiscard]] const PidState& pid_state() const { return pid_; }
  [[nodiscard]] bool adaptive() const { return config_.adapt_gains; }
  [[nodiscard]] const SpeedControllerConfig& config() const { return config_; }

 private:
  SpeedOutput held(SpeedFault fault) const;

  SpeedControllerConfig config_;
  std::optional<FuzzyGainScheduler> scheduler_;
  PidState pid_{};
  double last_cmd_mps2_ = 0.0;
  /// d(signal)/dt from tick to tick: the raw rate clamped to [lo, hi], then low-passed (first
  /// order, tau). The first sample after a reset only sets the previous value (rate stays 0).
  struct LowPassRate {
    double prev = 0.0;
    double rate_f = 0.0;
    bool has_prev = false;
    void update(double x, double dt_s, double tau_s, double lo, double hi);
  };
  LowPassRate target_rate_;  ///< feed-forward: d(target)/dt, unclamped
  LowPassRate cap_rate_;     ///< approach: d(cap)/dt within the envelope; reset while the cap is +inf
};

}  // namespace sp::ctl
