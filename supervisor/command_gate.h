// The last line before actuation: the proposed controller command is forwarded only inside
// what the decision allows. Deny by default.
//
// Contract (pure):
//   - axis inactive (not engaged, or overridden by the operator) -> that axis is 0: the
//     "passthrough" command: actuation applies nothing and the operator's pedals/wheel act;
//   - forced acceleration present (and finite) -> it replaces the proposal, clamped into the
//     braking envelope [emergency_decel_mps2, 0] and into decision.accel when that is well formed
//     (a malformed interval does not cancel a forced brake);
//   - otherwise the proposal is clamped into decision.accel and +-curvature_limit_1pm;
//   - whatever is forwarded lies inside the envelope [emergency_decel_mps2, accel_max_mps2];
//   - a non-finite proposal (on either axis, active or not) is never forwarded: acceleration falls back to min(0, accel.max)
//     clamped into the interval, curvature to hold_curvature_1pm; replaced = true (the
//     Supervisor raises kControllerNonFinite, a critical fault, on its next step).
//   The returned command is always finite.
#pragma once

#include "common/vehicle_state.h"
#include "supervisor/limits.h"
#include "supervisor/supervisor_io.h"

namespace sp::sup {

struct GateResult {
  ActuatorCommand command;
  bool replaced = false;  ///< a non-finite proposal was replaced
};

[[nodiscard]] GateResult gate_command(const SupervisorDecision& decision,
                                      const ActuatorCommand& proposed, double hold_curvature_1pm,
                                      const AccelLimits& envelope);

}  // namespace sp::sup
