#include "supervisor/faults.h"

namespace sp::sup {

using enum Severity;

namespace {
constexpr bool table_in_enum_order() {
  for (std::size_t i = 0; i < kFaultCount; ++i) {
    if (static_cast<std::size_t>(kFaultTable[i].fault) != i) return false;
  }
  return true;
}
}  // namespace
static_assert(table_in_enum_order(), "kFaultTable must list every Fault in enum order");

std::string_view fault_name(Fault f) { return kFaultTable.at(static_cast<std::size_t>(f)).name; }
Severity fault_severity(Fault f) {
  return kFaultTable.at(static_cast<std::size_t>(f)).severity;
}

bool FaultSet::any_soft() const {
  for (const auto& row : kFaultTable) {
    if (row.severity == kSoft && test(row.fault)) return true;
  }
  return false;
}

bool FaultSet::any_critical() const {
  for (const auto& row : kFaultTable) {
    if (row.severity == kCritical && test(row.fault)) return true;
  }
  return false;
}

std::string FaultSet::names() const {
  std::string out;
  for (const auto& row : kFaultTable) {
    if (!test(row.fault)) continue;
    if (!out.empty()) out += ',';
    out += row.name;
  }
  return out;
}

}  // namespace sp::sup
