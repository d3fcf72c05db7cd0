// Closed-loop tests of the speed controller on sp::sim::LongitudinalModel (0.3 s actuator lag,
// accel/brake limits, drag), using the same scenario as bench/controllers/controller_steps.
#include "controllers/speed_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/controllers/step_scenario.h"
#include "common/units.h"
#include "controllers/speed_config_io.h"

namespace sp::ctl {
namespace {

constexpr double kDt = 0.01;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* kConfig = "assets/controllers/speed_controller.yaml";
const double kBand = kph_to_mps(0.5);

// Bounds the steps must meet (both controllers). Overshoot 1 kph is ~3 % of the 30 kph step;
// settling into ±0.5 kph: the 0→30 step needs >= 4.2 s at the 2 m/s^2 / 2.5 m/s^3 limits.
struct StepBound {
  double max_overshoot_kph;
  double max_settling_s;
};
constexpr StepBound kBounds[] = {{1.0, 8.0}, {1.0, 5.0}, {0.5, 4.0}};

SpeedController make(bool adaptive) {
  return adaptive ? make_speed_controller(kConfig) : make_fixed_gain_controller(kConfig);
}

// A braking ramp like SpeedNet's before the barrier: 8 m/s held, then -1.5 m/s^2 down to 2 m/s,
// held, with the target updated at 20 Hz (camera rate) and held between updates. Returns the
// largest speed excess over the ramping target and the largest |command| step per tick.
struct RampResult {
  double max_lag_mps = 0.0, max_cmd_step = 0.0, final_error_mps = 0.0;
};
RampResult run_ramp(SpeedController& c) {
  sim::LongitudinalModel car(sim::VehicleParams{}, 8.0);
  c.reset(0.0);
  RampResult r;
  double target = 8.0, prev_cmd = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const double t = k * kDt;
    if (k % 5 == 0) target = std::clamp(8.0 - 1.5 * std::max(0.0, t - 3.0), 2.0, 8.0);
    const SpeedOutput out = c.step({target, car.speed_mps(), std::nullopt}, kDt);
    car.step(out.accel_mps2, kDt);
    if (t > 3.0) r.max_lag_mps = std::max(r.max_lag_mps, car.speed_mps() - target);
    if (k > 0) r.max_cmd_step = std::max(r.max_cmd_step, std::abs(out.accel_mps2 - prev_cmd));
    prev_cmd = out.accel_mps2;
    r.final_error_mps = car.speed_mps() - target;
  }
  return r;
}

TEST(SpeedControllerFeedForward, FollowsARampingTargetWithLessLagWithinTheLimits) {
  SpeedControllerSetup setup = load_speed_setup(kConfig);
  ASSERT_EQ(setup.config.feedforward_gain, 1.0) << "the shipped tuning";
  SpeedController with_ff = make_speed_controller(kConfig);
  setup.config.feedforward_gain = 0.0;  // the same controller, pure feedback
  SpeedController without(setup.config, FuzzyGainScheduler::load(setup.rule_base_path));
  const RampResult ff = run_ramp(with_ff), fb = run_ramp(without);
  RecordProperty("max_lag_ff_mps", std::to_string(ff.max_lag_mps));
  RecordProperty("max_lag_feedback_mps", std::to_string(fb.max_lag_mps));
  // Pure feedback lags a -1.5 m/s^2 ramp by about a/kp ~ 1.2 m/s (plus the actuator lag).
  EXPECT_GT(fb.max_lag_mps, 0.9);
  EXPECT_LT(ff.max_lag_mps, 0.6 * fb.max_lag_mps) << "with " << ff.max_lag_mps << " without " << fb.max_lag_mps;
  for (const RampResult& r : {ff, fb}) {
    EXPECT_LE(r.max_cmd_step, 2.5 * kDt + 1e-9) << "jerk limit";
    EXPECT_LT(std::abs(r.final_error_mps), kph_to_mps(0.5));
  }
}

// The supervisor's cap ahead of a bend or an obstacle: a braking curve
// v_cap(s) = sqrt(vc^2 + 2 b (s_c - s)) down to vc = 5 m/s at s_c = 60 m, the network's target
// (9 m/s) above it, the car accelerating from v0 towards it. The supervisor's gate is modelled
// as it acts: above cap + 0.05 m/s no positive command. Returns the ticks the gate clipped the
// command and the largest step of the executed command.
struct CapApproach {
  double max_executed_step = 0.0;
  int clipped_ticks = 0;
};
CapApproach run_cap_approach(SpeedController& c, double b, double v0) {
  sim::LongitudinalModel car(sim::VehicleParams{}, v0);
  c.reset(0.0);
  CapApproach r;
  double s = 0.0, prev = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double cap = std::sqrt(25.0 + 2.0 * b * std::max(0.0, 60.0 - s));
    SpeedInput in{std::min(9.0, cap), car.speed_mps(), std::nullopt};
    in.cap_mps = cap;
    double cmd = c.step(in, kDt).accel_mps2;
    if (car.speed_mps() > cap + 0.05 && cmd > 0.0) cmd = 0.0, ++r.clipped_ticks;
    car.step(cmd, kDt);
    s += car.speed_mps() * kDt;
    if (k > 0) r.max_executed_step = std::max(r.max_executed_step, std::abs(cmd - prev));
    prev = cmd;
  }
  return r;
}

TEST(SpeedControllerApproach, EasesOffBeforeAFallingCapInsteadOfBeingClampedByIt) {
  SpeedControllerSetup setup = load_speed_setup(kConfig);
  ASSERT_GT(setup.config.approach_jerk_mps3, 0.0) << "the shipped tuning has the approach bound";
  setup.config.approach_jerk_mps3 = 0.0;  // the same controller without it
  const SpeedControllerConfig off = setup.config;
  int clipped_without = 0;
  // Every braking curve the supervisor draws: the curve preview (2.0 m/s^2) and the stop cap
  // (2.5 m/s^2) at most.
  for (double b : {1.0, 1.5, 2.0, 2.5}) {
    for (double v0 : {2.0, 4.0}) {
      SpeedController with = make_speed_controller(kConfig);
      SpeedController without(off, FuzzyGainScheduler::load(setup.rule_base_path));
      const CapApproach a = run_cap_approach(with, b, v0), o = run_cap_approach(without, b, v0);
      clipped_without += o.clipped_ticks;
      // With the bound the car rides the cap down: the gate never clips it and the executed
      // command stays inside the jerk limit on every tick.
      EXPECT_EQ(a.clipped_ticks, 0) << "b " << b << " v0 " << v0;
      EXPECT_LE(a.max_executed_step, 2.5 * kDt + 1e-9) << "b " << b << " v0 " << v0;
      if (o.clipped_ticks > 0) {
        EXPECT_GT(o.max_executed_step, 2.5 * kDt + 1e-9) << "b " << b << " v0 " << v0;
      }
    }
  }
  // Without it the car overshoots the steeper curves and the gate steps the command to 0.
  EXPECT_GT(clipped_without, 0);
}

TEST(SpeedControllerApproach, NoCapOrACapFarAboveChangesNothing) {
  SpeedController a = make(true), b = make(true);
  for (int k = 0; k < 800; ++k) {
    const double target = k < 400 ? 8.0 : 3.0;
    SpeedInput plain{target, 0.01 * k, std::nullopt}, capped = plain;
    capped.cap_mps = 1e3;  // far above: the sqrt term never binds
    const SpeedOutput x = a.step(plain, kDt), y = b.step(capped, kDt);
    ASSERT_DOUBLE_EQ(x.accel_mps2, y.accel_mps2) << "tick " << k;
    EXPECT_FALSE(y.approach_limited);
  }
}

class SpeedSteps : public ::testing::TestWithParam<bool> {};

TEST_P(SpeedSteps, OvershootAndSettlingAreBounded) {
  SpeedController c = make(GetParam());
  const bench::ScenarioRun run = bench::run_steps(c, sim::VehicleParams{}, bench::default_steps());
  ASSERT_EQ(run.windows.size(), 3u);
  EXPECT_EQ(run.faults, 0u);
  for (std::size_t w = 0; w < run.windows.size(); ++w) {
    const auto& win = run.windows[w];
    const StepMetrics m =
        step_metrics(run.trace, win.begin, win.end, win.initial_mps, win.final_mps, kBand);
    SCOPED_TRACE(win.label);
    EXPECT_LE(mps_to_kph(m.overshoot_mps), kBounds[w].max_overshoot_kph);
    ASSERT_TRUE(m.settling_time_s);
    EXPECT_LE(*m.settling_time_s, kBounds[w].max_settling_s);
    EXPECT_LE(mps_to_kph(m.final_error_mps), 0.5);
  }
}

TEST_P(SpeedSteps, EnvelopeAndJerkHoldOnEveryTick) {
  SpeedController c = make(GetParam());
  const bench::ScenarioRun run = bench::run_steps(c, sim::VehicleParams{}, bench::default_steps());
  double prev = 0.0;
  for (std::size_t k = 0; k < run.trace.size(); ++k) {
    const double a = run.trace.accel_cmd_mps2[k];
    ASSERT_GE(a, -3.5) << "tick " << k;
    ASSERT_LE(a, 2.0) << "tick " << k;
    ASSERT_LE(std::abs(a - prev), 2.5 * kDt + 1e-12) << "tick " << k;
    prev = a;
  }
}

INSTANTIATE_TEST_SUITE_P(FuzzyAndFixed, SpeedSteps, ::testing::Values(true, false),
                         [](const auto& p) { return p.param ? "fuzzy" : "fixed"; });

TEST(SpeedController, FuzzyAdaptationDoesNotLoseToFixedGainsOnOvershootOrOffset) {
  SpeedController fuzzy = make(true), fixed = make(false);
  const auto steps = bench::default_steps();
  const auto rf = bench::run_steps(fuzzy, sim::VehicleParams{}, steps);
  const auto rx = bench::run_steps(fixed, sim::VehicleParams{}, steps);
  for (std::size_t w = 0; w < rf.windows.size(); ++w) {
    const auto& win = rf.windows[w];
    const StepMetrics mf =
        step_metrics(rf.trace, win.begin, win.end, win.initial_mps, win.final_mps, kBand);
    const StepMetrics mx =
        step_metrics(rx.trace, win.begin, win.end, win.initial_mps, win.final_mps, kBand);
    SCOPED_TRACE(win.label);
    EXPECT_LE(mf.overshoot_mps, mx.overshoot_mps + 1e-9);
    EXPECT_LE(mf.final_error_mps, mx.final_error_mps + 1e-9);
  }
}

// A long saturation: the car can only reach 0.5 m/s^2 (a steep hill / weak powertrain), so the
// command sits at the 2.0 m/s^2 envelope for ~17 s. Without anti-windup the integral would grow
// to +integral_limit and the car overshoot by several kph once it arrives. With it, the integral
// never winds up in the error's direction (back-calculation may pull it negative, towards the
// achievable output, which is what bounds the overshoot) and stays inside its limit.
class AntiWindupUnderSaturation : public ::testing::TestWithParam<AntiWindup> {};

TEST_P(AntiWindupUnderSaturation, IntegralAndOvershootStayBounded) {
  SpeedControllerSetup setup = load_speed_setup(kConfig);
  setup.config.gains.anti_windup = GetParam();
  SpeedController c(setup.config, FuzzyGainScheduler::load(setup.rule_base_path));
  sim::VehicleParams weak;
  weak.max_accel_mps2 = 0.5;
  sim::LongitudinalModel car(weak);
  const double target = kph_to_mps(30.0);
  double max_speed = 0.0, max_integral = 0.0, max_abs_integral = 0.0;
  int saturated_ticks = 0;
  for (int k = 0; k < 4000; ++k) {
    const SpeedOutput out = c.step({target, car.speed_mps(), std::nullopt}, kDt);
    saturated_ticks += out.accel_mps2 == 2.0;
    max_integral = std::max(max_integral, c.pid_state().integral);
    max_abs_integral = std::max(max_abs_integral, std::abs(c.pid_state().integral));
    max_speed = std::max(max_speed, car.step(out.accel_mps2, kDt));
  }
  EXPECT_GT(saturated_ticks, 1000);  // the scenario really saturates for > 10 s
  EXPECT_LE(mps_to_kph(max_speed - target), 1.0);
  EXPECT_LE(max_integral, 0.5);
  EXPECT_LE(max_abs_integral, setup.config.gains.integral_limit);
  EXPECT_NEAR(car.speed_mps(), target, kBand);
}

INSTANTIATE_TEST_SUITE_P(Modes, AntiWindupUnderSaturation,
                         ::testing::Values(AntiWindup::kConditional, AntiWindup::kBackCalculation),
                         [](const auto& p) {
                           return p.param == AntiWindup::kConditional ? "conditional"
                                                                      : "back_calculation";
                         });

TEST(SpeedController, ZeroDtReturnsTheLastCommandWithoutTouchingState) {
  SpeedController c = make(true);
  for (int k = 0; k < 50; ++k) c.step({5.0, 0.0, std::nullopt}, kDt);
  const double last = c.last_command_mps2();
  const PidState before = c.pid_state();
  const SpeedOutput out = c.step({30.0, 0.0, std::nullopt}, 0.0);
  EXPECT_EQ(out.fault, SpeedFault::kNone);
  EXPECT_DOUBLE_EQ(out.accel_mps2, last);
  EXPECT_DOUBLE_EQ(c.pid_state().integral, before.integral);
  EXPECT_DOUBLE_EQ(c.pid_state().prev_measurement, before.prev_measurement);
}

TEST(SpeedController, NegativeOrNanDtIsAFaultAndHoldsTheCommand) {
  SpeedController c = make(true);
  for (int k = 0; k < 50; ++k) c.step({5.0, 0.0, std::nullopt}, kDt);
  const double last = c.last_command_mps2();
  for (double dt : {-kDt, kNaN}) {
    const SpeedOutput out = c.step({5.0, 0.0, std::nullopt}, dt);
    EXPECT_EQ(out.fault, SpeedFault::kBadDt);
    EXPECT_DOUBLE_EQ(out.accel_mps2, last);
  }
  EXPECT_DOUBLE_EQ(c.last_command_mps2(), last);
}

TEST(SpeedController, NonFiniteInputsHoldTheLastCommandAndReportAFault) {
  SpeedController c = make(true);
  for (int k = 0; k < 50; ++k) c.step({5.0, 0.0, std::nullopt}, kDt);
  const double last = c.last_command_mps2();
  const double inf = std::numeric_limits<double>::infinity();
  for (const SpeedInput& in :
       {SpeedInput{kNaN, 1.0, std::nullopt}, SpeedInput{5.0, kNaN, std::nullopt},
        SpeedInput{inf, 1.0, std::nullopt}, SpeedInput{5.0, 1.0, kNaN}, SpeedInput{5.0, 1.0, std::nullopt, kNaN}}) {
    const SpeedOutput out = c.step(in, kDt);
    EXPECT_EQ(out.fault, SpeedFault::kNonFiniteInput);
    EXPECT_DOUBLE_EQ(out.accel_mps2, last);
  }
  // The fault is per tick: a good input resumes control from the held command.
  const SpeedOutput resumed = c.step({5.0, 1.0, std::nullopt}, kDt);
  EXPECT_EQ(resumed.fault, SpeedFault::kNone);
  EXPECT_LE(std::abs(resumed.accel_mps2 - last), 2.5 * kDt + 1e-12);
}

TEST(SpeedController, EmergencyRequestUnlocksHarderBrakingWithItsOwnJerkAndFloor) {
  SpeedController c = make(true);
  sim::LongitudinalModel car(sim::VehicleParams{}, 15.0);
  c.reset();
  double prev = 0.0, min_cmd = 0.0;
  for (int k = 0; k < 150; ++k) {  // request -6 m/s^2 for 1.5 s, target stop
    const SpeedOutput out = c.step({0.0, car.speed_mps(), -6.0}, kDt);
    EXPECT_TRUE(out.emergency);
    EXPECT_GE(out.accel_mps2, -6.0);
    EXPECT_LE(std::abs(out.accel_mps2 - prev), 10.0 * kDt + 1e-12);
    prev = out.accel_mps2;
    min_cmd = std::min(min_cmd, out.accel_mps2);
    car.step(out.accel_mps2, kDt);
  }
  EXPECT_NEAR(min_cmd, -6.0, 1e-9);
  // Request released: the command unwinds into the nominal envelope on the emergency jerk.
  for (int k = 0; k < 100; ++k) {
    const SpeedOutput out = c.step({0.0, car.speed_mps(), std::nullopt}, kDt);
    EXPECT_LE(std::abs(out.accel_mps2 - prev), 10.0 * kDt + 1e-12);
    prev = out.accel_mps2;
    car.step(out.accel_mps2, kDt);
  }
  EXPECT_GE(prev, -3.5);
  // A request beyond the floor is clamped to it.
  SpeedController d = make(true);
  double lowest = 0.0;
  for (int k = 0; k < 300; ++k)
    lowest = std::min(lowest, d.step({0.0, 20.0, -20.0}, kDt).accel_mps2);
  EXPECT_DOUBLE_EQ(lowest, -8.0);
}

TEST(SpeedController, EmergencyRequestAboveTheNominalFloorChangesNothing) {
  SpeedController c = make(true);
  for (int k = 0; k < 300; ++k) {
    const SpeedOutput out = c.step({0.0, 20.0, -2.0}, kDt);
    EXPECT_FALSE(out.emergency);
    EXPECT_GE(out.accel_mps2, -3.5);
  }
}

TEST(SpeedController, StopRequestHoldsTheBrakeAtStandstill) {
  SpeedController c = make(true);
  const auto run = bench::run_steps(c, sim::VehicleParams{}, {{0.0, 5.0}}, kph_to_mps(10.0));
  EXPECT_DOUBLE_EQ(run.trace.speed_mps.back(), 0.0);
  EXPECT_DOUBLE_EQ(run.trace.accel_cmd_mps2.back(), -1.0);
  EXPECT_DOUBLE_EQ(c.pid_state().integral, 0.0);
}

TEST(SpeedController, RunsAreDeterministic) {
  SpeedController a = make(true), b = make(true);
  const auto ra = bench::run_steps(a, sim::VehicleParams{}, bench::default_steps());
  const auto rb = bench::run_steps(b, sim::VehicleParams{}, bench::default_steps());
  EXPECT_EQ(ra.trace.accel_cmd_mps2, rb.trace.accel_cmd_mps2);
  EXPECT_EQ(ra.trace.speed_mps, rb.trace.speed_mps);
}

TEST(SpeedController, InvalidConfigOrMissingSchedulerIsRefusedAtConstruction) {
  SpeedControllerConfig bad;
  bad.adapt_gains = false;
  bad.jerk_limit_mps3 = 0.0;
  EXPECT_THROW(SpeedController{bad}, std::invalid_argument);
  SpeedControllerConfig adaptive;
  EXPECT_THROW(SpeedController{adaptive}, std::invalid_argument);
}

}  // namespace
}  // namespace sp::ctl
