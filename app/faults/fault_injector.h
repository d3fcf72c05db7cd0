// Applies one fault case of the matrix (fault_case.h) to a running simulated run over CAN
// (rt::SimRun with over_can) from an instant on.
//
// Contract: install() once before the run (hooks in place, inactive); activate(t_s) at the
// injection instant. Persistent faults (freeze, stall, 50 % rate, bus faults, speed sensor)
// last until the end of the run; bursts (frame drop, NaN, latency) last their stated length;
// operator overrides are scripted into the operator from t_s on. Deterministic: the only
// random parameters (override length, obstacle distance) are drawn at construction.
#pragma once

#include <cstdint>
#include <optional>

#include "runtime/sim/sim_run.h"
#include "app/faults/fault_case.h"

namespace sp::app {

struct InjectionParams {
  double override_s = 1.0;  ///< operator gas / steer override length
  /// The triangle appears when the front bumper is this fraction of the required stop
  /// distance required(v) before it: inside the stop distance, yet physically stoppable at
  /// the emergency deceleration.
  double obstacle_fraction = 0.85;
  static InjectionParams draw(std::uint64_t seed);
};

class FaultInjector {
 public:
  static constexpr double kNanBurst_s = 0.25;
  static constexpr double kLatencySpikeLength_s = 0.3;
  static constexpr double kLatencySpikeAge_s = 0.4;
  static constexpr double kFrameDrop_s = 0.06;  ///< one 50 ms camera period (+ a tick)
  static constexpr double kWheelSpeedScale = 0.5;

  FaultInjector(const FaultCaseSpec& spec, const InjectionParams& params)
      : spec_(spec), params_(params) {}

  void install(rt::SimRun& run);
  void activate(rt::SimRun& run, double t_s);

  [[nodiscard]] bool active() const { return t0_s_.has_value(); }
  [[nodiscard]] const FaultCaseSpec& spec() const { return spec_; }
  [[nodiscard]] const InjectionParams& params() const { return params_; }
  /// When the operator lets go again (overrides only).
  [[nodiscard]] double override_end_s() const;

 private:
  void edit(sup::SupervisorInput& in);

  FaultCaseSpec spec_;
  InjectionParams params_;
  std::optional<double> t0_s_;
  sup::FrameMeta held_frame_;  ///< the frame the camera shows while it misbehaves
  sup::NetworkOutputs held_nets_;
  std::uint64_t last_seen_sequence_ = 0;
  std::uint64_t new_frames_ = 0;   ///< new frames since injection (50 % rate)
  sup::SupervisorInput previous_;  ///< the last unmodified input (frame before a drop)
};

}  // namespace sp::app
