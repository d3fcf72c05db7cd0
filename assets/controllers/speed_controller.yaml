# Speed controller tuning (sp::ctl::load_speed_setup). Units in the key names; every key is
# optional and defaults to SpeedControllerConfig. Design and sources: docs/controllers.md.
pid:
  kp: 1.3                          # (m/s^2) per (m/s) of speed error
  ki: 0.1                          # (m/s^2) per (m/s * s)
  kd: 0.3                          # (m/s^2) per (m/s^2), on the measured acceleration
  derivative_tau_s: 0.05           # derivative low-pass
  integral_limit_mps2: 1.5         # |I| bound
  anti_windup: conditional         # or: back_calculation
  back_calculation_gain_1ps: 2.0
envelope:                          # ISO 15622 ACC nominal limits
  min_accel_mps2: -3.5
  max_accel_mps2: 2.0
  jerk_limit_mps3: 2.5
emergency:                         # supervisor-requested braking
  min_accel_floor_mps2: -8.0
  jerk_limit_mps3: 10.0
standstill:
  standstill_speed_mps: 0.05
  stop_approach_speed_mps: 0.3
  hold_accel_mps2: -1.0
feedforward:                       # target-rate feed-forward (docs/controllers.md)
  gain: 1.0                        # u += gain * d(target)/dt
  tau_s: 0.3                       # low-pass of the target rate
approach:                          # eases off below a falling supervisor cap (docs/controllers.md)
  jerk_mps3: 1.0                   # u <= d(cap)/dt + sqrt(2 * jerk * (cap - v)); 0: off
fuzzy:
  enabled: true
  rule_base: speed_gain_rules.fll  # relative to this file
