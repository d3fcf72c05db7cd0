#include "runtime/sim/lap_events.h"

namespace sp::rt {

std::optional<sim::LapEvent::Kind> lap_event_kind(sup::EventKind kind) {
  using K = sim::LapEvent::Kind;
  switch (kind) {
    case sup::EventKind::kEmergencyBrakeStart: return K::EmergencyBrake;
    case sup::EventKind::kOperatorTakeover: return K::Takeover;
    case sup::EventKind::kTakeoverRequest:
    case sup::EventKind::kMinimalRiskStop:
    case sup::EventKind::kCommandReplaced: return K::Intervention;
    default: return std::nullopt;
  }
}

}  // namespace sp::rt
