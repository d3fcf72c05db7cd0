#include "supervisor/takeover_state_machine.h"

namespace sp::sup {

std::string_view state_name(State s) {
  switch (s) {
    case State::kDisengaged: return "disengaged";
    case State::kEngaged: return "engaged";
    case State::kOverriding: return "overriding";
    case State::kSoftDisabling: return "soft_disabling";
    case State::kMinimalRiskStop: return "minimal_risk_stop";
  }
  return "unknown";
}

std::string_view trigger_name(Trigger t) {
  switch (t) {
    case Trigger::kBrake: return "brake";
    case Trigger::kCancel: return "cancel";
    case Trigger::kStandstill: return "standstill";
    case Trigger::kTimerExpired: return "timer_expired";
    case Trigger::kCriticalFault: return "critical_fault";
    case Trigger::kSoftFault: return "soft_fault";
    case Trigger::kGas: return "gas";
    case Trigger::kSteerTorque: return "steer_torque";
    case Trigger::kEngage: return "engage";
    case Trigger::kOverrideReleased: return "override_released";
    case Trigger::kNone: return "none";
  }
  return "unknown";
}

State transition(State from, Trigger trigger) {
  using enum State;
  // Operator brake / cancel win everywhere, in the same tick.
  if (trigger == Trigger::kBrake || trigger == Trigger::kCancel) return kDisengaged;

  switch (from) {
    case kDisengaged:
      return trigger == Trigger::kEngage ? kEngaged : kDisengaged;

    case kEngaged:
    case kOverriding:
      switch (trigger) {
        case Trigger::kCriticalFault: return kMinimalRiskStop;
        case Trigger::kSoftFault: return kSoftDisabling;
        case Trigger::kGas:
        case Trigger::kSteerTorque: return kOverriding;
        case Trigger::kOverrideReleased: return kEngaged;
        default: return from;
      }

    case kSoftDisabling:
      switch (trigger) {
        case Trigger::kTimerExpired:
        case Trigger::kCriticalFault: return kMinimalRiskStop;
        case Trigger::kGas: return kDisengaged;  // operator answers the takeover request
        default: return kSoftDisabling;          // faults clearing do not re-engage
      }

    case kMinimalRiskStop:
      switch (trigger) {
        case Trigger::kStandstill:
        case Trigger::kGas: return kDisengaged;
        default: return kMinimalRiskStop;
      }
  }
  return kDisengaged;  // unreachable for valid states; deny by default
}

Trigger select_trigger(State state, const TriggerInputs& in) {
  // Rows in priority order (the Trigger enum order); the first present wins.
  const std::pair<bool, Trigger> rows[] = {
      {in.brake, Trigger::kBrake},
      {in.cancel, Trigger::kCancel},
      // Gas answers a takeover request even while the fault that raised it is still active.
      {(state == State::kSoftDisabling || state == State::kMinimalRiskStop) && in.gas, Trigger::kGas},
      {state == State::kMinimalRiskStop && in.standstill, Trigger::kStandstill},
      {state == State::kSoftDisabling && in.timer_expired, Trigger::kTimerExpired},
      {in.critical_fault, Trigger::kCriticalFault},
      {in.soft_fault, Trigger::kSoftFault},
      {in.gas, Trigger::kGas},
      {in.steer_torque, Trigger::kSteerTorque},
      {state == State::kOverriding, Trigger::kOverrideReleased},
      {in.engage, Trigger::kEngage},
  };
  for (const auto& [present, trigger] : rows) {
    if (present) return trigger;
  }
  return Trigger::kNone;
}

}  // namespace sp::sup
