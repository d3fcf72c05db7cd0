// Takeover state machine: who controls the car, as a pure transition table.
//
// Contract: each tick the supervisor reduces its inputs to ONE trigger, the highest-priority
// one present (select_trigger), and the next state is transition(state, trigger). The table
// is total (every state x every trigger has an entry; tests enumerate all of them):
//   - operator brake or cancel disengages from any state in the same tick;
//   - the only way into Engaged is an Engage trigger from Disengaged (engage button rising
//     edge with every no-entry check passing), or the end of an override; never from
//     SoftDisabling / MinimalRiskStop, so there is no automatic re-engage;
//   - a soft fault starts SoftDisabling (takeover request); its tick countdown ends in
//     MinimalRiskStop; a critical fault goes to MinimalRiskStop at once;
//   - gas or steer torque in Engaged is an override; gas during a takeover request or a
//     minimal-risk stop is the operator taking over (Disengaged), ranked right after brake and
//     cancel there, so it wins over the still-active fault that raised the request;
//   - a minimal-risk stop ends Disengaged at standstill.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace sp::sup {

enum class State : std::uint8_t {
  kDisengaged,       ///< operator drives; supervisor commands nothing
  kEngaged,          ///< system drives, inside the limits
  kOverriding,       ///< engaged, operator overrides: gas -> longitudinal, torque -> lateral
  kSoftDisabling,    ///< takeover request; system still drives, no positive accel
  kMinimalRiskStop,  ///< bounded decel and jerk to standstill, then Disengaged
};
inline constexpr std::array kAllStates = {State::kDisengaged, State::kEngaged, State::kOverriding,
                                          State::kSoftDisabling, State::kMinimalRiskStop};

/// In descending priority: select_trigger returns the first one present (except gas, which
/// ranks right after cancel in SoftDisabling and MinimalRiskStop).
enum class Trigger : std::uint8_t {
  kBrake,             ///< brake pedal pressed
  kCancel,            ///< cancel button
  kStandstill,        ///< in MinimalRiskStop and speed <= standstill speed
  kTimerExpired,      ///< in SoftDisabling and the takeover countdown ran out
  kCriticalFault,     ///< any critical fault active
  kSoftFault,         ///< any soft fault active
  kGas,               ///< gas pedal pressed
  kSteerTorque,       ///< |driver torque| above the override threshold
  kOverrideReleased,  ///< in Overriding with neither gas nor torque
  kEngage,            ///< engage rising edge and no no-entry condition
  kNone,
};
inline constexpr std::array kAllTriggers = {
    Trigger::kBrake,       Trigger::kCancel,    Trigger::kStandstill,
    Trigger::kTimerExpired, Trigger::kCriticalFault, Trigger::kSoftFault,
    Trigger::kGas,         Trigger::kSteerTorque, Trigger::kOverrideReleased,
    Trigger::kEngage,      Trigger::kNone};

[[nodiscard]] std::string_view state_name(State s);
[[nodiscard]] std::string_view trigger_name(Trigger t);

/// The table. Pure and total.
[[nodiscard]] State transition(State from, Trigger trigger);

/// What the supervisor saw this tick, already reduced to booleans.
struct TriggerInputs {
  bool brake = false;
  bool cancel = false;
  bool standstill = false;     ///< meaningful only in MinimalRiskStop
  bool timer_expired = false;  ///< meaningful only in SoftDisabling
  bool critical_fault = false;
  bool soft_fault = false;
  bool gas = false;
  bool steer_torque = false;
  bool engage = false;         ///< rising edge AND no no-entry condition
};

/// Highest-priority trigger present, given the current state (standstill, timer and
/// override-released only exist in their own state).
[[nodiscard]] Trigger select_trigger(State state, const TriggerInputs& in);

/// True in the states where the system is in control of at least one axis.
[[nodiscard]] constexpr bool is_active(State s) { return s != State::kDisengaged; }

}  // namespace sp::sup
