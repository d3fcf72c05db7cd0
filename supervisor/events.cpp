#include "supervisor/events.h"

namespace sp::sup {

std::string_view event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::kStateChanged: return "state_changed";
    case EventKind::kEngageRefused: return "engage_refused";
    case EventKind::kFaultRaised: return "fault_raised";
    case EventKind::kFaultCleared: return "fault_cleared";
    case EventKind::kSpeedCapApplied: return "speed_cap_applied";
    case EventKind::kSpeedCapReleased: return "speed_cap_released";
    case EventKind::kEmergencyBrakeStart: return "emergency_brake_start";
    case EventKind::kEmergencyBrakeEnd: return "emergency_brake_end";
    case EventKind::kStandstillHoldReleased: return "standstill_hold_released";
    case EventKind::kTakeoverRequest: return "takeover_request";
    case EventKind::kMinimalRiskStop: return "minimal_risk_stop";
    case EventKind::kOperatorTakeover: return "operator_takeover";
    case EventKind::kCommandReplaced: return "command_replaced";
    case EventKind::kPathConflict: return "path_conflict";
    case EventKind::kStandstillTimeout: return "standstill_timeout";
    case EventKind::kLateralSourceChanged: return "lateral_source_changed";
  }
  return "unknown";
}

}  // namespace sp::sup
