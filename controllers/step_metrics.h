// Step-response figures of a longitudinal controller trace, shared by the closed-loop tests and
// bench/controllers. Pure analysis of recorded samples; knows nothing of the vehicle model.
//
// Definitions (one step = samples [begin, end) with the target constant at final_mps):
//   overshoot   max excursion beyond final_mps in the step's direction (m/s, >= 0)
//   settling    time from the first sample until the speed enters final_mps +- band_mps and
//               stays there to the end of the window; empty when it is outside at the end
//   rms error   sqrt(mean((target - speed)^2)) over the window
//   max jerk    max |a_cmd[k] - a_cmd[k-1]| / dt over the window (the command, not the car)
//   final error |final_mps - speed| at the last sample (steady-state offset)
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace sp::ctl {

struct ControlTrace {
  std::vector<double> t_s;
  std::vector<double> target_mps;
  std::vector<double> speed_mps;
  std::vector<double> accel_cmd_mps2;

  void push(double t, double target, double speed, double accel_cmd) {
    t_s.push_back(t);
    target_mps.push_back(target);
    speed_mps.push_back(speed);
    accel_cmd_mps2.push_back(accel_cmd);
  }
  [[nodiscard]] std::size_t size() const { return t_s.size(); }
};

struct StepMetrics {
  double overshoot_mps = 0.0;
  std::optional<double> settling_time_s;
  double rms_error_mps = 0.0;
  double max_jerk_mps3 = 0.0;
  double final_error_mps = 0.0;
  double min_accel_cmd_mps2 = 0.0;
  double max_accel_cmd_mps2 = 0.0;
};

/// Requires begin < end <= trace.size().
StepMetrics step_metrics(const ControlTrace& trace, std::size_t begin, std::size_t end,
                         double initial_mps, double final_mps, double band_mps);

}  // namespace sp::ctl
