// One closed-loop run of one fault case, measured: the one runtime drives the simulated car
// behind the CAN link (rt::SimRun over_can, the oracle or the shipped networks), the
// fault is injected at a seeded random instant while the car drives (>= 5 m/s), and the run
// goes on until the case's safe state has held for hold_s (or the bound has passed).
//
// Measured from the injection instant t0:
//   reaction_s   first tick showing the case's reaction (fault flag, emergency brake, ...)
//   safe_s       first tick the safe state holds (it must then hold for hold_s)
//   safe_bound_s the case's bound, from the speed at t0 and the supervisor's limits:
//                  minimal-risk stop: reaction bound [+ 3 s takeover countdown if soft]
//                                     + v0/|decel| + |decel|/(2 jerk) + 0.3 s lag + 0.5 s
//                  obstacle:          reaction bound + v0/a_brake(4 m/s^2) + 0.3 s lag + 0.5 s
//                  operator brake:    reaction bound;  gas / steer: override length + 0.5 s
//   max decel / jerk of the car's achieved acceleration after t0; collisions over the run.
// passed = reaction within its bound, safe state within its bound and held, 0 collisions.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "runtime/sim/sim_run.h"
#include "app/faults/fault_case.h"

namespace sp::app {

/// The matrix's safety driver: engages at 1 s, hands off (ignores takeover requests: the worst
/// case the minimal-risk stop exists for), drives a car the system released while rolling.
rt::OperatorConfig fault_matrix_operator();

struct FaultRunOptions {
  rt::SimRunOptions run = default_run();  ///< seed is replaced by the run's seed
  static rt::SimRunOptions default_run();
  double earliest_injection_s = 5.0;
  double latest_injection_s = 45.0;  ///< the instant is uniform in [earliest, latest] ...
  double min_speed_mps = 5.0;        ///< ... then the first tick at or above this speed
  double hold_s = 1.0;               ///< the safe state must last this long
  double continue_window_s = 5.0;    ///< observation window of tolerated faults
  /// When set, one CSV row per tick from t = 0 (app/faults/run_trace.h): why a run failed.
  std::ostream* trace = nullptr;
};

struct FaultRunResult {
  FaultCaseId id = FaultCaseId::kCameraFreeze;
  std::uint64_t seed = 0;
  bool injected = false;
  double t_inject_s = 0.0;
  double v_inject_mps = 0.0;
  std::optional<double> reaction_s;  ///< nullopt: not observed (or none expected)
  std::optional<double> safe_s;
  double safe_bound_s = 0.0;
  bool safe_held = false;
  double max_decel_mps2 = 0.0;    ///< most negative achieved acceleration after t0 (<= 0)
  double max_jerk_mps3 = 0.0;     ///< largest |da/dt| of the achieved acceleration after t0
  int collisions = 0;             ///< over the whole run
  bool unexpected_fault = false;  ///< kContinues cases: a fault or a state change appeared
  std::string end_state;
  bool passed = false;
  std::string failure;  ///< why not passed ("" when passed)
};

[[nodiscard]] FaultRunResult run_fault_case(const sim::Track& track, FaultCaseId id,
                                            std::uint64_t seed,
                                            const FaultRunOptions& options = {});

}  // namespace sp::app
