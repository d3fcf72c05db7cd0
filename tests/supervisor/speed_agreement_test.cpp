#include "supervisor/speed_agreement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::sup {
namespace {

TEST(SupSpeedAgreement, AgreeingSourcesNeverFault) {
  SpeedAgreement a(SpeedAgreementLimits{});
  for (int k = 0; k < 200; ++k) EXPECT_FALSE(a.update(0.01, 10.0, 11.0));  // 10% < 15%
  EXPECT_EQ(a.disagreement_s(), 0.0);
}

TEST(SupSpeedAgreement, DisagreementMustPersist) {
  const SpeedAgreementLimits l;  // persist 0.2 s
  SpeedAgreement a(l);
  for (int k = 0; k < 19; ++k) EXPECT_FALSE(a.update(0.01, 10.0, 0.0)) << k;
  EXPECT_TRUE(a.update(0.01, 10.0, 0.0));
  EXPECT_FALSE(a.update(0.01, 10.0, 10.0)) << "clears at once";
  // A short glitch never faults.
  for (int k = 0; k < 100; ++k) EXPECT_FALSE(a.update(0.01, 10.0, k % 10 == 0 ? 0.0 : 10.0));
}

TEST(SupSpeedAgreement, NonFiniteCountsAsDisagreement) {
  SpeedAgreement a(SpeedAgreementLimits{});
  bool f = false;
  for (int k = 0; k < 25; ++k) f = a.update(0.01, 5.0, std::nan(""));
  EXPECT_TRUE(f);
  EXPECT_TRUE(a.update(std::nan(""), std::nan(""), 5.0)) << "bad dt holds the timer";
}

}  // namespace
}  // namespace sp::sup
