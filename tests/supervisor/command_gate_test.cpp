#include "supervisor/command_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::sup {
namespace {

SupervisorDecision engaged_decision() {
  SupervisorDecision d;
  d.state = State::kEngaged;
  d.engaged = d.active = d.longitudinal_active = d.lateral_active = true;
  d.accel = {-3.5, 2.0};
  d.curvature_limit_1pm = 0.2;
  return d;
}

TEST(SupCommandGate, DenyByDefault) {
  const SupervisorDecision d;  // default-constructed: disengaged, nothing active
  const GateResult r = gate_command(d, ActuatorCommand{1.5, 0.1}, 0.0);
  EXPECT_EQ(r.command.accel_mps2, 0.0);
  EXPECT_EQ(r.command.curvature_1pm, 0.0);
  EXPECT_FALSE(r.replaced);
}

TEST(SupCommandGate, ClampsIntoTheDecisionLimits) {
  const SupervisorDecision d = engaged_decision();
  EXPECT_EQ(gate_command(d, {5.0, 0.5}, 0.0).command.accel_mps2, 2.0);
  EXPECT_EQ(gate_command(d, {5.0, 0.5}, 0.0).command.curvature_1pm, 0.2);
  EXPECT_EQ(gate_command(d, {-9.0, -0.5}, 0.0).command.accel_mps2, -3.5);
  EXPECT_EQ(gate_command(d, {-9.0, -0.5}, 0.0).command.curvature_1pm, -0.2);
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0).command.accel_mps2, 1.0) << "inside: untouched";
}

TEST(SupCommandGate, ForcedAccelerationWins) {
  SupervisorDecision d = engaged_decision();
  d.forced_accel_mps2 = -6.0;
  d.accel = {-6.0, -6.0};
  EXPECT_EQ(gate_command(d, {2.0, 0.0}, 0.0).command.accel_mps2, -6.0);
}

TEST(SupCommandGate, EachAxisCanBeOverriddenSeparately) {
  SupervisorDecision d = engaged_decision();
  d.lateral_active = false;
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0).command.curvature_1pm, 0.0);
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0).command.accel_mps2, 1.0);
  d = engaged_decision();
  d.longitudinal_active = false;
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0).command.accel_mps2, 0.0);
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0).command.curvature_1pm, 0.1);
}

TEST(SupCommandGate, NonFiniteIsReplacedNeverForwarded) {
  const SupervisorDecision d = engaged_decision();
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  for (const ActuatorCommand bad : {ActuatorCommand{nan, 0.1}, ActuatorCommand{1.0, nan},
                                    ActuatorCommand{inf, -inf}, ActuatorCommand{nan, nan}}) {
    const GateResult r = gate_command(d, bad, 0.05);
    EXPECT_TRUE(r.replaced);
    EXPECT_TRUE(std::isfinite(r.command.accel_mps2));
    EXPECT_TRUE(std::isfinite(r.command.curvature_1pm));
    EXPECT_LE(r.command.accel_mps2, 1.0) << "fallback never accelerates more than proposed";
  }
  EXPECT_EQ(gate_command(d, {nan, nan}, 0.05).command.accel_mps2, 0.0) << "coast";
  EXPECT_EQ(gate_command(d, {nan, nan}, 0.05).command.curvature_1pm, 0.05) << "hold";
  EXPECT_TRUE(gate_command(SupervisorDecision{}, {nan, 0.0}, 0.0).replaced)
      << "flagged even when nothing is forwarded";
  SupervisorDecision broken = engaged_decision();
  broken.curvature_limit_1pm = nan;
  broken.accel = {nan, 2.0};
  EXPECT_EQ(gate_command(broken, {0.0, 0.1}, 0.0).command.curvature_1pm, 0.0);
  EXPECT_EQ(gate_command(broken, {1.0, 0.1}, 0.0).command.accel_mps2, 0.0);
  broken.accel = {1.0, -1.0};
  EXPECT_EQ(gate_command(broken, {1.0, 0.1}, 0.0).command.accel_mps2, 0.0);
}

}  // namespace
}  // namespace sp::sup
