#include "supervisor/command_gate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::sup {
namespace {

const AccelLimits kEnvelope{};  // -6.0 (emergency) ... +2.0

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
  const GateResult r = gate_command(d, ActuatorCommand{1.5, 0.1}, 0.0, kEnvelope);
  EXPECT_EQ(r.command.accel_mps2, 0.0);
  EXPECT_EQ(r.command.curvature_1pm, 0.0);
  EXPECT_FALSE(r.replaced);
}

TEST(SupCommandGate, ClampsIntoTheDecisionLimits) {
  const SupervisorDecision d = engaged_decision();
  EXPECT_EQ(gate_command(d, {5.0, 0.5}, 0.0, kEnvelope).command.accel_mps2, 2.0);
  EXPECT_EQ(gate_command(d, {5.0, 0.5}, 0.0, kEnvelope).command.curvature_1pm, 0.2);
  EXPECT_EQ(gate_command(d, {-9.0, -0.5}, 0.0, kEnvelope).command.accel_mps2, -3.5);
  EXPECT_EQ(gate_command(d, {-9.0, -0.5}, 0.0, kEnvelope).command.curvature_1pm, -0.2);
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0, kEnvelope).command.accel_mps2, 1.0) << "inside: untouched";
}

TEST(SupCommandGate, ForcedAccelerationWins) {
  SupervisorDecision d = engaged_decision();
  d.forced_accel_mps2 = -6.0;
  d.accel = {-6.0, -6.0};
  EXPECT_EQ(gate_command(d, {2.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, -6.0);
}

// Regression (review): the gate forwarded forced_accel as given. A forced value outside the
// braking envelope or the decision's interval is clamped; a malformed interval keeps the brake.
TEST(SupCommandGate, ForcedAccelerationIsClampedToTheEnvelopeAndInterval) {
  SupervisorDecision d = engaged_decision();
  d.forced_accel_mps2 = -20.0;
  d.accel = {-20.0, -20.0};
  EXPECT_EQ(gate_command(d, {0.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, -6.0);
  d.forced_accel_mps2 = 3.0;  // a forced command never accelerates
  d.accel = {-3.5, 2.0};
  EXPECT_EQ(gate_command(d, {0.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, 0.0);
  d.forced_accel_mps2 = -5.0;  // inside the envelope, below the interval: the interval binds
  d.accel = {-3.5, -3.5};
  EXPECT_EQ(gate_command(d, {0.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, -3.5);
  d.accel = {std::nan(""), 1.0};  // malformed interval: the forced brake still acts
  EXPECT_EQ(gate_command(d, {1.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, -5.0);
  d.forced_accel_mps2 = std::nan("");  // a NaN forced value is ignored, deny by default
  EXPECT_EQ(gate_command(d, {1.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, 0.0);
  d.accel = {-20.0, 20.0};  // a too-wide interval: the envelope binds the proposal
  d.forced_accel_mps2.reset();
  EXPECT_EQ(gate_command(d, {15.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, 2.0);
  EXPECT_EQ(gate_command(d, {-15.0, 0.0}, 0.0, kEnvelope).command.accel_mps2, -6.0);
}

TEST(SupCommandGate, EachAxisCanBeOverriddenSeparately) {
  SupervisorDecision d = engaged_decision();
  d.lateral_active = false;
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0, kEnvelope).command.curvature_1pm, 0.0);
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0, kEnvelope).command.accel_mps2, 1.0);
  d = engaged_decision();
  d.longitudinal_active = false;
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0, kEnvelope).command.accel_mps2, 0.0);
  EXPECT_EQ(gate_command(d, {1.0, 0.1}, 0.0, kEnvelope).command.curvature_1pm, 0.1);
}

TEST(SupCommandGate, NonFiniteIsReplacedNeverForwarded) {
  const SupervisorDecision d = engaged_decision();
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  for (const ActuatorCommand bad : {ActuatorCommand{nan, 0.1}, ActuatorCommand{1.0, nan},
                                    ActuatorCommand{inf, -inf}, ActuatorCommand{nan, nan}}) {
    const GateResult r = gate_command(d, bad, 0.05, kEnvelope);
    EXPECT_TRUE(r.replaced);
    EXPECT_TRUE(std::isfinite(r.command.accel_mps2));
    EXPECT_TRUE(std::isfinite(r.command.curvature_1pm));
    EXPECT_LE(r.command.accel_mps2, 1.0) << "fallback never accelerates more than proposed";
  }
  EXPECT_EQ(gate_command(d, {nan, nan}, 0.05, kEnvelope).command.accel_mps2, 0.0) << "coast";
  EXPECT_EQ(gate_command(d, {nan, nan}, 0.05, kEnvelope).command.curvature_1pm, 0.05) << "hold";
  EXPECT_TRUE(gate_command(SupervisorDecision{}, {nan, 0.0}, 0.0, kEnvelope).replaced)
      << "flagged even when nothing is forwarded";
  SupervisorDecision broken = engaged_decision();
  broken.curvature_limit_1pm = nan;
  broken.accel = {nan, 2.0};
  EXPECT_EQ(gate_command(broken, {0.0, 0.1}, 0.0, kEnvelope).command.curvature_1pm, 0.0);
  EXPECT_EQ(gate_command(broken, {1.0, 0.1}, 0.0, kEnvelope).command.accel_mps2, 0.0);
  broken.accel = {1.0, -1.0};
  EXPECT_EQ(gate_command(broken, {1.0, 0.1}, 0.0, kEnvelope).command.accel_mps2, 0.0);
}

}  // namespace
}  // namespace sp::sup
