#include "app/faults/fault_case.h"

namespace sp::app {
namespace {

constexpr bool table_in_order() {
  for (std::size_t i = 0; i < kFaultCases.size(); ++i)
    if (static_cast<std::size_t>(kFaultCases[i].id) != i) return false;
  return true;
}
static_assert(table_in_order(), "kFaultCases must list every FaultCaseId in order");

}  // namespace

const FaultCaseSpec& fault_case(FaultCaseId id) {
  return kFaultCases[static_cast<std::size_t>(id)];
}

std::string_view safe_state_name(SafeState s) {
  switch (s) {
    case SafeState::kMinimalRiskStop:
      return "standstill after minimal-risk stop";
    case SafeState::kStoppedBeforeObstacle:
      return "standstill before the obstacle";
    case SafeState::kOperatorInControl:
      return "disengaged, operator driving";
    case SafeState::kResumed:
      return "engaged again after the override";
    case SafeState::kContinues:
      return "engaged throughout";
  }
  return "?";
}

}  // namespace sp::app
