#include "supervisor/minimal_risk_profile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::sup {
namespace {

TEST(SupMinimalRiskProfile, RampsAtTheJerkBoundAndHolds) {
  const MinimalRiskLimits l;
  const MrmProfile p = mrm_profile(MrmKind::kSoft, l);
  EXPECT_EQ(p.decel_mps2, l.soft_decel_mps2);
  double a = 0.0;
  int ticks = 0;
  while (a > p.decel_mps2) {
    const double next = next_mrm_accel_mps2(a, p, 0.01);
    EXPECT_LE(std::abs(next - a), p.jerk_mps3 * 0.01 + 1e-12);
    a = next;
    ++ticks;
  }
  EXPECT_NEAR(ticks, -p.decel_mps2 / p.jerk_mps3 / 0.01, 1.0) << "|decel| / jerk, in ticks";
  EXPECT_EQ(next_mrm_accel_mps2(a, p, 0.01), p.decel_mps2) << "holds without overshoot";
}

TEST(SupMinimalRiskProfile, RecoversUpwardFromEmergencyAndGuardsInputs) {
  const MinimalRiskLimits l;
  const MrmProfile p = mrm_profile(MrmKind::kCritical, l);
  EXPECT_EQ(p.decel_mps2, l.critical_decel_mps2);
  EXPECT_EQ(p.jerk_mps3, l.critical_jerk_mps3);
  EXPECT_NEAR(next_mrm_accel_mps2(-6.0, p, 0.01), -6.0 + p.jerk_mps3 * 0.01, 1e-12);
  EXPECT_EQ(next_mrm_accel_mps2(-1.0, p, 0.0), -1.0) << "dt = 0 holds";
  EXPECT_EQ(next_mrm_accel_mps2(-1.0, p, std::nan("")), -1.0);
  EXPECT_EQ(next_mrm_accel_mps2(std::nan(""), p, 0.01), p.decel_mps2);
}

}  // namespace
}  // namespace sp::sup
