#include "supervisor/faults.h"

#include <gtest/gtest.h>

#include <set>

namespace sp::sup {
namespace {

TEST(SupFaults, TableNamesEveryFaultOnce) {
  std::set<std::string_view> names;
  for (const FaultInfo& row : kFaultTable) names.insert(row.name);
  EXPECT_EQ(names.size(), kFaultCount);
  EXPECT_EQ(fault_name(Fault::kCameraFrozen), "camera_frozen");
}

TEST(SupFaults, ClassificationMatchesTheDesign) {
  // Soft: the supervisor can hold/replace the bad input through the takeover countdown.
  for (Fault f : {Fault::kCameraStale, Fault::kCameraFrozen, Fault::kCameraRateLow,
                  Fault::kSpeedNetNonFinite, Fault::kSpeedNetLate, Fault::kLateralNetOutOfRange,
                  Fault::kScenarioInputInvalid}) {
    EXPECT_EQ(fault_severity(f), Severity::kSoft) << fault_name(f);
  }
  // Critical: the vehicle interface or the supervisor's own inputs are untrustworthy.
  for (Fault f : {Fault::kVehicleMsgTimeout, Fault::kHeartbeatLost, Fault::kCounterErrors,
                  Fault::kChecksumErrors, Fault::kSpeedDisagreement, Fault::kTimeInvalid,
                  Fault::kVehicleStateInvalid, Fault::kControllerNonFinite}) {
    EXPECT_EQ(fault_severity(f), Severity::kCritical) << fault_name(f);
  }
}

TEST(SupFaults, FaultSetOperations) {
  FaultSet a;
  EXPECT_FALSE(a.any());
  EXPECT_EQ(a.names(), "");
  a.set(Fault::kCameraStale);
  a.set(Fault::kHeartbeatLost);
  EXPECT_TRUE(a.any_soft());
  EXPECT_TRUE(a.any_critical());
  EXPECT_EQ(a.names(), "camera_stale,heartbeat_lost");
  a.set(Fault::kHeartbeatLost, false);
  EXPECT_FALSE(a.any_critical());
  FaultSet b;
  b.set(Fault::kSpeedDisagreement);
  b |= a;
  EXPECT_TRUE(b.test(Fault::kCameraStale));
  EXPECT_EQ(b.minus(a).names(), "speed_disagreement");
  EXPECT_FALSE(b.minus(b).any());
  EXPECT_NE(a, b);
  FaultSet only_critical;
  only_critical.set(Fault::kTimeInvalid);
  EXPECT_FALSE(only_critical.any_soft());
  EXPECT_EQ(only_critical.bits(), 1u << static_cast<unsigned>(Fault::kTimeInvalid));
}

}  // namespace
}  // namespace sp::sup
