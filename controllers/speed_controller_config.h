// Configuration of the longitudinal (speed) controller. Every default carries its unit and
// source; validate() runs at load time (STYLE.md item 5), never in the loop.
//
// Limits (docs/controllers.md, "Limits"):
//  - nominal envelope -3.5 ... +2.0 m/s^2 and jerk 2.5 m/s^3: ISO 15622 ACC comfort limits
//    (the decel figure is the high-speed one, kept at all speeds as the conservative choice);
//  - emergency: the supervisor may lower the decel bound per tick, never below
//    emergency_min_accel_floor_mps2 (about 0.8 g, dry asphalt), with its own jerk limit.
#pragma once

#include <string>

#include "controllers/pid.h"

namespace sp::ctl {

struct SpeedControllerConfig {
  PidGains gains{};         ///< nominal gains; output unit m/s^2
  bool adapt_gains = true;  ///< false: fixed-gain baseline (scales = 1)

  double min_accel_mps2 = -3.5;  ///< nominal decel bound (ISO 15622)
  double max_accel_mps2 = 2.0;   ///< nominal accel bound (ISO 15622)
  double jerk_limit_mps3 = 2.5;  ///< |du/dt| bound on the nominal path (ISO 15622)

  double emergency_min_accel_floor_mps2 = -8.0;  ///< hardest decel a request may unlock
  double emergency_jerk_limit_mps3 = 10.0;       ///< |du/dt| bound while an emergency is active

  double standstill_speed_mps = 0.05;        ///< target at or below this is a stop request
  double stop_approach_speed_mps = 0.3;      ///< below this (stop requested) hold the brake
  double standstill_hold_accel_mps2 = -1.0;  ///< brake-hold command at standstill, < 0

  /// Target-rate feed-forward: u += gain * d(target)/dt, the rate low-passed with tau and
  /// clamped to the nominal envelope. 0 turns it off (pure feedback, the baseline). A ramping
  /// target (a net slowing down for the barrier) is then followed without the P-only lag.
  double feedforward_gain = 0.0;     ///< dimensionless, in [0, 2]
  double feedforward_tau_s = 0.3;    ///< rate low-pass, > 0

  /// Jerk-limited approach to the supervisor's speed cap (SpeedInput::cap_mps). Below the cap
  /// the command is at most d(cap)/dt + sqrt(2 * approach_jerk * (cap - speed)): the largest
  /// acceleration relative to the cap that can still be taken back at approach_jerk before the
  /// speed meets it. A car accelerating hard under a cap that falls (a curve's braking curve
  /// ahead, a stop cap) eases off early instead of overshooting and being clamped to 0 by the
  /// supervisor (a command step). d(cap)/dt is low-passed with feedforward_tau_s, its raw value
  /// clamped to the envelope (a cap that steps gives a blip, not an impulse). The bound never
  /// moves the command faster than the jerk window. 0 turns it off (the baseline); else in
  /// (0, jerk_limit_mps3].
  double approach_jerk_mps3 = 0.0;

  /// Empty when usable, else the first problem found (field name first).
  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::ctl
