// The control core — the law every command runs: released controllers reset to the measured
// state (0 where it is not finite), the map-path lateral fallback during perception faults
// (and only then), the gate's enabled axes, the bumpless reset after a forced deceleration.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controllers/speed_config_io.h"
#include "runtime/control_core.h"

namespace sp::rt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ControlCore make_core() {
  return ControlCore(sup::SupervisorLimits{}, ctl::make_speed_controller("assets/controllers/speed_controller.yaml"),
                     ctl::CurvatureLimits{});
}

/// A healthy engaged-ready input at t: 5 m/s, fresh frame and outputs.
TickInputs healthy(double t, std::uint64_t frame_seq, bool engage) {
  TickInputs in;
  in.tick = static_cast<std::uint64_t>(std::lround(t * 100));
  sup::SupervisorInput& s = in.supervisor;
  s.t_s = t;
  s.dt_s = 0.01;
  s.vehicle.speed_mps = 5.0;
  s.second_speed_mps = 5.0;
  s.frame = {frame_seq, t - std::fmod(t, 0.05), 1000 + frame_seq};
  s.nets = {6.0, s.frame.stamp_s, 0.01, s.frame.stamp_s};
  s.op.engage = engage;
  return in;
}

/// Engages the core (2 s of healthy ticks with an engage press) and returns the time reached.
double engage(ControlCore& core) {
  double t = 0.0;
  for (int i = 0; i < 200; ++i, t += 0.01) {
    const auto seq = static_cast<std::uint64_t>(i / 5 + 1);
    core.step(healthy(t, seq, i >= 50 && i < 60));
  }
  EXPECT_EQ(core.outputs().decision.state, sup::State::kEngaged);
  return t;
}

TEST(ControlCore, ReleasedControllersFollowTheMeasuredStateAndIgnoreNaN) {
  ControlCore core = make_core();
  TickInputs in = healthy(0.0, 1, false);
  in.supervisor.vehicle.accel_mps2 = -0.7;
  in.supervisor.vehicle.curvature_1pm = 0.02;
  const TickOutputs& out = core.step(in);
  EXPECT_EQ(out.decision.state, sup::State::kDisengaged);
  EXPECT_EQ(out.proposed.accel_mps2, -0.7);
  EXPECT_EQ(out.proposed.curvature_1pm, 0.02);
  EXPECT_FALSE(out.accel_enabled);
  EXPECT_FALSE(out.steer_enabled);
  in.supervisor.t_s = 0.01;
  in.supervisor.vehicle.accel_mps2 = kNaN;  // over CAN before the first motion message
  EXPECT_EQ(core.step(in).proposed.accel_mps2, 0.0);
}

TEST(ControlCore, EngagedBothAxesAreEnabledAndTheNetworkCurvatureIsFollowed) {
  ControlCore core = make_core();
  double t = engage(core);
  TickInputs in = healthy(t, 41, false);
  in.supervisor.fallback_curvature_1pm = -0.05;  // a map follower exists but no perception fault
  const TickOutputs& out = core.step(in);
  EXPECT_TRUE(out.accel_enabled);
  EXPECT_TRUE(out.steer_enabled);
  EXPECT_GT(out.proposed.curvature_1pm, 0.0);  // towards the network's +0.01, not the map's
}

TEST(ControlCore, DuringAPerceptionFaultTheLateralAxisFollowsTheMapPath) {
  ControlCore core = make_core();
  double t = engage(core);
  double last = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.01) {
    TickInputs in = healthy(t, 41, false);  // the frame sequence stops: a stalled camera
    in.supervisor.frame.stamp_s = 1.95;
    in.supervisor.fallback_curvature_1pm = -0.05;
    const TickOutputs& out = core.step(in);
    last = out.proposed.curvature_1pm;
  }
  EXPECT_TRUE(core.outputs().decision.faults.test(sup::Fault::kCameraStale));
  EXPECT_EQ(core.outputs().decision.lateral_source, sup::LateralSource::kFallback);
  EXPECT_TRUE(core.outputs().steer_enabled);  // soft disable: the system still steers ...
  EXPECT_LT(last, 0.0);                       // ... along the map, not the held +0.01
}

TEST(ControlCore, WithoutAMapFollowerTheHeldCurvatureIsUsed) {
  ControlCore core = make_core();
  double t = engage(core);
  double last = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.01) {
    TickInputs in = healthy(t, 41, false);
    in.supervisor.frame.stamp_s = 1.95;
    last = core.step(in).proposed.curvature_1pm;  // fallback is NaN: no map
  }
  EXPECT_TRUE(core.outputs().decision.faults.test(sup::Fault::kCameraStale));
  EXPECT_EQ(core.outputs().decision.lateral_source, sup::LateralSource::kNetwork);
  EXPECT_GT(last, 0.0);
}

}  // namespace
}  // namespace sp::rt
