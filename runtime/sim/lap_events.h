// Supervisor events as lap events: which supervisor decisions the lap record counts.
//
//   kEmergencyBrakeStart                                -> EmergencyBrake
//   kOperatorTakeover                                   -> Takeover
//   kTakeoverRequest, kMinimalRiskStop, kCommandReplaced -> Intervention
//   everything else (state changes, caps, faults, ...)  -> not a lap event (run log only)
// A stop-distance violation (StopDistanceViolation) is the car getting inside the RSS stop
// distance, whoever drives: the stack emits it on the rising edge of decision.stop.inside.
#pragma once

#include <optional>

#include "supervisor/events.h"
#include "track_sim/lap_validator.h"

namespace sp::rt {

[[nodiscard]] std::optional<sim::LapEvent::Kind> lap_event_kind(sup::EventKind kind);

}  // namespace sp::rt
