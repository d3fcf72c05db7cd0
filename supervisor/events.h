// What the supervisor decided, as timestamped events for the run log, and the intervention
// counters the endurance report sums per lap.
//
// Contract: an event is emitted only when something changes (a state transition, a fault
// raised or cleared, a cap or emergency brake starting or ending, an engage refused, a
// command the gate had to replace); steady ticks emit nothing. Counters count rising edges.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sp::sup {

enum class EventKind : std::uint8_t {
  kStateChanged,         ///< detail: "<from>-><to> (<trigger>)"
  kEngageRefused,        ///< detail: the no-entry reasons
  kFaultRaised,          ///< detail: fault names now active that were not
  kFaultCleared,         ///< detail: fault names no longer active
  kSpeedCapApplied,      ///< target speed started being reduced; detail: binding cap
  kSpeedCapReleased,     ///< target speed no longer reduced
  kEmergencyBrakeStart,  ///< obstacle inside the stop distance while in control
  kEmergencyBrakeEnd,    ///< standstill reached (brake hold follows) or control released
  kStandstillHoldReleased,  ///< the obstacle moved away after an emergency stop
  kTakeoverRequest,      ///< soft disable started: audible/visual request to the operator
  kMinimalRiskStop,      ///< minimal-risk stop started; detail: "soft" or "critical"
  kOperatorTakeover,     ///< the operator took control while the system was in control
  kCommandReplaced,      ///< gate() replaced a non-finite proposed command
  kPathConflict,         ///< swept-path guard: detail "<obstacle|corridor_exit> s_m=.. curvature_1pm=.."
  kStandstillTimeout,    ///< liveness: stood engaged longer than the bound; detail: seconds
  kLateralSourceChanged, ///< detail: "network->fallback (<reason>)" or back
  kLast = kLateralSourceChanged,
};

[[nodiscard]] std::string_view event_kind_name(EventKind k);

struct Event {
  double t_s = 0.0;
  EventKind kind = EventKind::kStateChanged;
  std::string detail;
};

/// Rising-edge counts since construction (or reset()).
struct InterventionCounters {
  std::uint32_t speed_cap_applied = 0;
  std::uint32_t emergency_brakes = 0;
  std::uint32_t soft_disables = 0;       ///< takeover requests issued
  std::uint32_t minimal_risk_stops = 0;
  std::uint32_t operator_takeovers = 0;  ///< brake/cancel/gas while the system was in control
  std::uint32_t engage_refused = 0;
  std::uint32_t commands_replaced = 0;   ///< non-finite proposals caught by gate()
  std::uint32_t path_conflicts = 0;      ///< swept_path_conflict raised (takeover request follows)
  std::uint32_t standstill_timeouts = 0; ///< liveness bound exceeded (takeover request follows)
};

}  // namespace sp::sup
