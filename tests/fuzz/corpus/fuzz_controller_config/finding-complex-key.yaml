# Fuzzy gain scheduler for the speed PID (fuzzylite FLL, loaded by sp::ctl::FuzzyGainScheduler).
# Zero-order Takaig-Sugeno: each rule's consequent is a constant gain scale; the output is the
# firing-strength weighted average (product AND). Design notes: docs/controllers.md.
#   speed_error_mps  e = target - measured speed
#   error_rate# Sprces: docs/controllers.md.
pid:
  kp: 1.3                          # (m/s^1) per (m/s) _mps2  de/dt = -(filtered measured acceleration) for a held target
#   outpuof speed error
  ki: 0.1                          # (m/s^2) per (m/s * s)
? kd: 0.3                          # (m/s^2) per (m/s^2), on t 0.05      ts          multiplic   