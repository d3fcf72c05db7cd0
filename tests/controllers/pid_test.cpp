#include "controllers/pid.h"

#include <gtest/gtest.h>

namespace sp::ctl {
namespace {

TEST(PidGains, DefaultsValidateAndBadFieldsAreNamed) {
  EXPECT_EQ(PidGains{}.validate(), "");
  PidGains g;
  g.kp = -1;
  EXPECT_NE(g.validate().find("kp"), std::string::npos);
  g = {};
  g.integral_limit = 0;
  EXPECT_NE(g.validate().find("integral_limit"), std::string::npos);
  g = {};
  g.back_calculation_gain_1ps = 0;
  EXPECT_NE(g.validate().find("back_calculation_gain_1ps"), std::string::npos);
  g.anti_windup = AntiWindup::kConditional;  // kb unused then
  EXPECT_EQ(g.validate(), "");
}

TEST(Pid, ProportionalAndIntegralFollowTheLaw) {
  PidGains g{.kp = 2.0, .ki = 0.5, .kd = 0.0};
  PidState s;
  const PidTerms t1 = pid_update(g, {}, s, 10.0, 9.0, 0.1, -10, 10);
  EXPECT_DOUBLE_EQ(t1.p, 2.0);
  EXPECT_DOUBLE_EQ(t1.i, 0.0);         // I used this tick is the state before the update
  EXPECT_DOUBLE_EQ(s.integral, 0.05);  // ki * e * dt
  const PidTerms t2 = pid_update(g, {}, s, 10.0, 9.0, 0.1, -10, 10);
  EXPECT_DOUBLE_EQ(t2.output, 2.0 + 0.05);
}

TEST(Pid, DerivativeActsOnMeasurementOnlySoASetpointStepHasNoKick) {
  PidGains g{.kp = 0.0, .ki = 0.0, .kd = 1.0, .derivative_tau_s = 0.0};
  PidState s;
  pid_update(g, {}, s, 0.0, 5.0, 0.01, -100, 100);
  const PidTerms step = pid_update(g, {}, s, 50.0, 5.0, 0.01, -100, 100);
  EXPECT_DOUBLE_EQ(step.d, 0.0);
  const PidTerms rising = pid_update(g, {}, s, 50.0, 5.1, 0.01, -100, 100);
  EXPECT_NEAR(rising.d, -10.0, 1e-9);  // -kd * dy/dt
}

TEST(Pid, DerivativeFilterSmoothsARateStep) {
  PidGains g{.kp = 0.0, .ki = 0.0, .kd = 1.0, .derivative_tau_s = 0.09};
  PidState s;
  pid_update(g, {}, s, 0.0, 0.0, 0.01, -100, 100);
  const PidTerms t = pid_update(g, {}, s, 0.0, 0.01, 0.01, -100, 100);  // raw rate 1.0
  EXPECT_NEAR(t.d, -0.1, 1e-9);  // alpha = dt / (tau + dt) = 0.1
}

TEST(Pid, GainScalesMultiplyTheGains) {
  PidGains g{.kp = 1.0, .ki = 1.0, .kd = 0.0};
  PidState s;
  const PidTerms t = pid_update(g, {.kp = 3.0, .ki = 0.5, .kd = 1.0}, s, 1.0, 0.0, 0.1, -10, 10);
  EXPECT_DOUBLE_EQ(t.p, 3.0);
  EXPECT_DOUBLE_EQ(s.integral, 0.05);
}

TEST(Pid, OutputIsClampedAndSaturationReported) {
  PidGains g{.kp = 10.0, .ki = 0.0, .kd = 0.0};
  PidState s;
  const PidTerms t = pid_update(g, {}, s, 1.0, 0.0, 0.01, -3.5, 2.0);
  EXPECT_DOUBLE_EQ(t.output, 2.0);
  EXPECT_DOUBLE_EQ(t.unsaturated, 10.0);
  EXPECT_TRUE(t.saturated);
}

TEST(Pid, ConditionalIntegrationFreezesWhileSaturatedInTheErrorDirection) {
  PidGains g{.kp = 10.0, .ki = 1.0, .kd = 0.0, .anti_windup = AntiWindup::kConditional};
  PidState s;
  for (int k = 0; k < 1000; ++k) pid_update(g, {}, s, 1.0, 0.0, 0.01, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(s.integral, 0.0);
  // Error reversed while still saturated high: integration resumes (it pulls back inside).
  s.integral = 0.5;
  pid_update(g, {.kp = 0.0}, s, 0.0, 0.5, 0.01, -1.0, 0.1);
  EXPECT_LT(s.integral, 0.5);
}

TEST(Pid, BackCalculationTracksTheAchievableOutput) {
  PidGains g{.kp = 0.5,
             .ki = 1.0,
             .kd = 0.0,
             .integral_limit = 100.0,
             .anti_windup = AntiWindup::kBackCalculation,
             .back_calculation_gain_1ps = 5.0};
  PidState s;
  for (int k = 0; k < 3000; ++k) pid_update(g, {}, s, 10.0, 0.0, 0.01, -1.0, 1.0);
  // Equilibrium of I' = ki*e + kb*(u - P - I): I = (ki*e + kb*(u - P)) / kb = 2 + (1 - 5) = -2.
  EXPECT_NEAR(s.integral, -2.0, 1e-3);
}

TEST(Pid, IntegralIsBoundedByTheLimit) {
  PidGains g{.kp = 0.0,
             .ki = 10.0,
             .kd = 0.0,
             .integral_limit = 0.7,
             .anti_windup = AntiWindup::kConditional};
  PidState s;
  for (int k = 0; k < 1000; ++k) pid_update(g, {}, s, 1.0, 0.0, 0.01, -100, 100);
  EXPECT_DOUBLE_EQ(s.integral, 0.7);
}

}  // namespace
}  // namespace sp::ctl
