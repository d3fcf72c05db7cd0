// The takeover state machine, as a table: every state x every trigger, written out here as
// the specification and compared entry by entry with transition().
#include "supervisor/takeover_state_machine.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace sp::sup {
namespace {

using enum State;
constexpr State D = kDisengaged, E = kEngaged, O = kOverriding, S = kSoftDisabling,
                M = kMinimalRiskStop;

struct Row {
  Trigger trigger;
  State from_d, from_e, from_o, from_s, from_m;
};

// clang-format off
constexpr Row kSpec[] = {
  //  trigger                      Disengaged Engaged Overriding SoftDisabling MinimalRiskStop
  {Trigger::kBrake,                D,         D,      D,         D,            D},
  {Trigger::kCancel,               D,         D,      D,         D,            D},
  {Trigger::kStandstill,           D,         E,      O,         S,            D},
  {Trigger::kTimerExpired,         D,         E,      O,         M,            M},
  {Trigger::kCriticalFault,        D,         M,      M,         M,            M},
  {Trigger::kSoftFault,            D,         S,      S,         S,            M},
  {Trigger::kGas,                  D,         O,      O,         D,            D},
  {Trigger::kSteerTorque,          D,         O,      O,         S,            M},
  {Trigger::kOverrideReleased,     D,         E,      E,         S,            M},
  {Trigger::kEngage,               E,         E,      O,         S,            M},
  {Trigger::kNone,                 D,         E,      O,         S,            M},
};
// clang-format on

TEST(SupTakeoverStateMachine, EveryStateTimesEveryTriggerMatchesTheSpecTable) {
  std::set<Trigger> covered;
  for (const Row& row : kSpec) {
    covered.insert(row.trigger);
    const std::map<State, State> expected = {
        {D, row.from_d}, {E, row.from_e}, {O, row.from_o}, {S, row.from_s}, {M, row.from_m}};
    for (State from : kAllStates) {
      EXPECT_EQ(transition(from, row.trigger), expected.at(from))
          << state_name(from) << " x " << trigger_name(row.trigger);
    }
  }
  EXPECT_EQ(covered.size(), kAllTriggers.size()) << "the spec table must list every trigger";
}

TEST(SupTakeoverStateMachine, OnlyEngageFromDisengagedOrOverrideEndEntersEngaged) {
  for (State from : kAllStates) {
    for (Trigger t : kAllTriggers) {
      if (transition(from, t) != E || from == E) continue;
      const bool engage = from == D && t == Trigger::kEngage;
      const bool override_end = from == O && t == Trigger::kOverrideReleased;
      EXPECT_TRUE(engage || override_end) << state_name(from) << " x " << trigger_name(t);
    }
  }
}

TEST(SupTakeoverStateMachine, SelectTriggerFollowsPriority) {
  TriggerInputs all;
  all.brake = all.cancel = all.standstill = all.timer_expired = all.critical_fault =
      all.soft_fault = all.gas = all.steer_torque = all.engage = true;
  EXPECT_EQ(select_trigger(E, all), Trigger::kBrake);
  all.brake = false;
  EXPECT_EQ(select_trigger(E, all), Trigger::kCancel);
  all.cancel = false;
  EXPECT_EQ(select_trigger(M, all), Trigger::kGas) << "gas answers the takeover request";
  EXPECT_EQ(select_trigger(S, all), Trigger::kGas) << "gas answers the takeover request";
  all.gas = false;
  EXPECT_EQ(select_trigger(M, all), Trigger::kStandstill);
  EXPECT_EQ(select_trigger(S, all), Trigger::kTimerExpired);
  all.gas = true;
  EXPECT_EQ(select_trigger(E, all), Trigger::kCriticalFault) << "standstill/timer need their state";
  all.critical_fault = false;
  EXPECT_EQ(select_trigger(E, all), Trigger::kSoftFault);
  all.soft_fault = false;
  EXPECT_EQ(select_trigger(E, all), Trigger::kGas);
  all.gas = false;
  EXPECT_EQ(select_trigger(E, all), Trigger::kSteerTorque);
  all.steer_torque = false;
  EXPECT_EQ(select_trigger(O, all), Trigger::kOverrideReleased);
  EXPECT_EQ(select_trigger(D, all), Trigger::kEngage);
  EXPECT_EQ(select_trigger(D, TriggerInputs{}), Trigger::kNone);
  EXPECT_EQ(select_trigger(E, TriggerInputs{}), Trigger::kNone);
}

TEST(SupTakeoverStateMachine, NamesAreDistinct) {
  std::set<std::string_view> states, triggers;
  for (State s : kAllStates) states.insert(state_name(s));
  for (Trigger t : kAllTriggers) triggers.insert(trigger_name(t));
  EXPECT_EQ(states.size(), kAllStates.size());
  EXPECT_EQ(triggers.size(), kAllTriggers.size());
  EXPECT_EQ(state_name(static_cast<State>(99)), "unknown");
  EXPECT_EQ(trigger_name(static_cast<Trigger>(99)), "unknown");
  EXPECT_EQ(transition(static_cast<State>(99), Trigger::kNone), D) << "deny by default";
}

TEST(SupTakeoverStateMachine, ActiveMeansNotDisengaged) {
  for (State s : kAllStates) EXPECT_EQ(is_active(s), s != D);
}

// Regression (review): select_trigger ranked the faults above gas, so gas while the fault that
// raised the takeover request was still active did not take over (docs: any pedal does).
TEST(SupTakeoverStateMachine, GasTakesOverWhileTheFaultIsStillActive) {
  TriggerInputs in;
  in.gas = true;
  in.soft_fault = true;
  EXPECT_EQ(transition(S, select_trigger(S, in)), D);
  in.critical_fault = true;
  EXPECT_EQ(transition(S, select_trigger(S, in)), D);
  EXPECT_EQ(transition(M, select_trigger(M, in)), D);
  in.soft_fault = false;
  EXPECT_EQ(transition(M, select_trigger(M, in)), D);
  // In Engaged a fault still wins over gas: the takeover request is raised first.
  EXPECT_EQ(transition(E, select_trigger(E, in)), M);
}

}  // namespace
}  // namespace sp::sup
