// The speed-step scenario shared by bench/controllers (the comparison table and plot) and the
// closed-loop tests in tests/controllers, so the tests certify exactly what the bench reports.
//
// A scenario is a list of held targets; the controller runs against sp::sim::LongitudinalModel
// at the physics rate with injected time (tick counter * dt), so every run is deterministic.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "common/units.h"
#include "controllers/speed_controller.h"
#include "controllers/step_metrics.h"
#include "track_sim/powertrain.h"

namespace sp::bench {

struct HeldTarget {
  double target_mps;
  double duration_s;
};

struct StepWindow {
  std::string label;  ///< e.g. "0→30 kph"
  std::size_t begin;  ///< first sample of the window
  std::size_t end;    ///< one past the last sample
  double initial_mps;
  double final_mps;
};

struct ScenarioRun {
  ctl::ControlTrace trace;
  std::vector<StepWindow> windows;
  std::size_t faults = 0;  ///< ticks on which the controller reported a fault
};

/// The three steps of issue 5: 0→30, 30→10, 10→0 kph, each held long enough to settle.
inline std::vector<HeldTarget> default_steps() {
  return {{kph_to_mps(30.0), 20.0}, {kph_to_mps(10.0), 20.0}, {kph_to_mps(0.0), 15.0}};
}

inline std::string kph_label(double from_mps, double to_mps) {
  return std::to_string(static_cast<int>(mps_to_kph(from_mps) + 0.5)) + "→" +
         std::to_string(static_cast<int>(mps_to_kph(to_mps) + 0.5)) + " kph";
}

/// Runs `steps` from `initial_mps` (car and controller at rest in their steady state there).
inline ScenarioRun run_steps(ctl::SpeedController& controller, const sim::VehicleParams& params,
                             const std::vector<HeldTarget>& steps, double initial_mps = 0.0,
                             double dt_s = 0.01) {
  ScenarioRun run;
  sim::LongitudinalModel car(params, initial_mps);
  long tick = 0;
  double from_mps = initial_mps;
  for (const HeldTarget& step : steps) {
    const auto n = static_cast<std::size_t>(step.duration_s / dt_s + 0.5);
    StepWindow window{kph_label(from_mps, step.target_mps), run.trace.size(), 0, from_mps,
                      step.target_mps};
    for (std::size_t k = 0; k < n; ++k, ++tick) {
      const double t_s = static_cast<double>(tick) * dt_s;
      const ctl::SpeedOutput out =
          controller.step({step.target_mps, car.speed_mps(), std::nullopt}, dt_s);
      if (out.fault != ctl::SpeedFault::kNone) ++run.faults;
      car.step(out.accel_mps2, dt_s);
      run.trace.push(t_s, step.target_mps, car.speed_mps(), out.accel_mps2);
    }
    window.end = run.trace.size();
    run.windows.push_back(window);
    from_mps = step.target_mps;
  }
  return run;
}

}  // namespace sp::bench
