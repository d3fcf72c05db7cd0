// One control tick's inputs and outputs: what the run log records and replay re-runs.
//
// TickInputs is everything the supervisor and the controllers read (plus the operator's own
// pedal/wheel command, which actuation applies on the axes the system does not control);
// TickOutputs is everything they produce. Replaying a log feeds TickInputs back into a fresh
// ControlCore and compares TickOutputs (app/runlog/replay.h).
#pragma once

#include <cstdint>

#include "common/vehicle_state.h"
#include "controllers/curvature_limiter.h"
#include "controllers/speed_controller.h"
#include "supervisor/supervisor_io.h"

namespace sp::app {

struct TickInputs {
  std::uint64_t tick = 0;          ///< physics step index
  sup::SupervisorInput supervisor; ///< vehicle, nets + stamps, frame meta, obstacle, op, bus
  ActuatorCommand manual;          ///< the operator's own pedals/wheel (passthrough axes)
};

struct TickOutputs {
  sup::SupervisorDecision decision;
  ctl::SpeedOutput speed;           ///< longitudinal controller (only stepped while active)
  ctl::CurvatureOutput curvature;   ///< lateral limiter (only stepped while active)
  ActuatorCommand proposed;         ///< controllers' proposal to the gate
  ActuatorCommand gated;            ///< Supervisor::gate's result
  ActuatorCommand actuated;         ///< gated + the operator's command on inactive axes
};

}  // namespace sp::app
