// One control tick's inputs and outputs: what the run log records and replay re-runs.
//
// TickInputs is everything the supervisor and the controllers read; TickOutputs is everything
// they produce, down to the Actuation's command and axes. Replaying a log feeds TickInputs
// back into a fresh ControlCore and compares TickOutputs (app/runlog/replay.h).
#pragma once

#include <cstdint>
#include <limits>

#include "common/vehicle_state.h"
#include "controllers/curvature_limiter.h"
#include "controllers/speed_controller.h"
#include "supervisor/supervisor_io.h"

namespace sp::rt {

struct TickInputs {
  std::uint64_t tick = 0;          ///< control tick index
  sup::SupervisorInput supervisor; ///< vehicle, nets + stamps, frame meta, obstacle, op, bus, map,
                                   ///< lateral fallback (fallback_curvature_1pm)
};

struct TickOutputs {
  sup::SupervisorDecision decision;
  ctl::SpeedOutput speed;           ///< longitudinal controller (only stepped while active)
  ctl::CurvatureOutput curvature;   ///< lateral limiter (only stepped while active)
  ActuatorCommand proposed;         ///< controllers' proposal to the gate
  ActuatorCommand gated;            ///< Supervisor::gate's result: what the vehicle is sent
  bool accel_enabled = false;       ///< the vehicle executes gated.accel_mps2
  bool steer_enabled = false;       ///< the vehicle executes gated.curvature_1pm
};

}  // namespace sp::rt
