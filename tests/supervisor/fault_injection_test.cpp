// Open-loop fault injection: one case per fault kind of the closed-loop matrix (docs/
// supervisor.md). Each case drives a healthy engaged car at ~8 m/s, injects its fault by
// changing SupervisorInput fields only (or the controller's proposal), and asserts
//   - the reaction (state / intervention) and the fault flag named for it,
//   - that the reaction comes within the case's detection bound,
//   - the safe end state (standstill, disengaged or holding the brake; or, for tolerated
//     glitches, still engaged with no fault) within the bound derived from the limits,
//   - every gated command inside the limits, no positive accel after the reaction, no
//     re-engagement.
// The plant is the point-mass with the sim's 0.3 s actuator lag (support/harness.h).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <iostream>
#include <optional>
#include <random>

#include "support/harness.h"

namespace sp::sup {
namespace {

using test::kTick_s;
using test::Plant;

enum class Expect { kTolerated, kSoftStop, kCriticalStop, kEmergencyBrake, kDisengage,
                    kOverrideLongitudinal, kOverrideLateral };

struct FaultCase {
  const char* name;
  Expect expect;
  std::optional<Fault> fault;  ///< flag that must be active at the reaction
  double detect_bound_s;       ///< injection -> reaction
  std::function<void(int since, int tick, SupervisorInput&, const Plant&)> inject;
  std::function<void(int since, ActuatorCommand&)> corrupt = [](int, ActuatorCommand&) {};
};

constexpr int kInjectTick = 300;  // 3 s of healthy engaged driving first
constexpr int kTotalTicks = 2000;

// Bound from injection to standstill for a stop with this profile, starting at v0.
double stop_bound_s(const SupervisorLimits& l, Expect e, double detect_s, double v0) {
  const bool soft = e == Expect::kSoftStop;
  const double decel = -(soft ? l.mrm.soft_decel_mps2 : l.mrm.critical_decel_mps2);
  const double jerk = soft ? l.mrm.soft_jerk_mps3 : l.mrm.critical_jerk_mps3;
  const double countdown_s = soft ? l.takeover.takeover_request_ticks * l.takeover.tick_s : 0.0;
  constexpr double kLag_s = 0.3, kSlack_s = 0.1;
  return detect_s + countdown_s + v0 / decel + decel / (2.0 * jerk) + kLag_s + kSlack_s;
}

std::vector<FaultCase> matrix() {
  // The newest frame (and so the network outputs) stays the one from before the injection.
  const auto hold_frame = [](SupervisorInput& in, int injected_at) {
    in.frame = test::camera_frame(injected_at - 1);
    in.nets.speed_stamp_s = in.nets.curvature_stamp_s = in.frame.stamp_s;
  };
  return {
      {"camera_freeze", Expect::kSoftStop, Fault::kCameraFrozen, 0.35,
       [](int since, int k, SupervisorInput& in, const Plant&) {
         in.frame.content_hash = test::camera_frame(k - since - 1).content_hash;
       }},
      {"camera_stall", Expect::kSoftStop, Fault::kCameraStale, 0.31,
       [=](int since, int k, SupervisorInput& in, const Plant&) { hold_frame(in, k - since); }},
      {"single_frame_drop", Expect::kTolerated, std::nullopt, 0.0,
       [=](int since, int k, SupervisorInput& in, const Plant&) {
         if (since < 5) hold_frame(in, k - since);
       }},
      {"half_frame_rate", Expect::kSoftStop, Fault::kCameraRateLow, 0.35,
       [](int, int k, SupervisorInput& in, const Plant&) {
         in.frame = test::camera_frame(k, 10);  // 10 Hz from here on
         in.frame.sequence += 1000;
         in.nets.speed_stamp_s = in.nets.curvature_stamp_s = in.frame.stamp_s;
       }},
      {"nan_burst", Expect::kSoftStop, Fault::kSpeedNetNonFinite, kTick_s,
       [](int since, int, SupervisorInput& in, const Plant&) {
         if (since < 5) in.nets.target_speed_mps = in.nets.curvature_1pm = std::nan("");
       }},
      {"latency_spike", Expect::kSoftStop, Fault::kSpeedNetLate, kTick_s,
       [](int since, int, SupervisorInput& in, const Plant&) {
         if (since < 20) in.nets.speed_stamp_s = in.nets.curvature_stamp_s = in.t_s - 0.4;
       }},
      {"short_latency_spike", Expect::kTolerated, std::nullopt, 0.0,
       [](int since, int, SupervisorInput& in, const Plant&) {
         if (since < 20) in.nets.speed_stamp_s = in.nets.curvature_stamp_s = in.t_s - 0.15;
       }},
      {"message_loss", Expect::kCriticalStop, Fault::kVehicleMsgTimeout, 0.07,
       [](int since, int, SupervisorInput& in, const Plant&) {
         in.bus.vehicle_msg_age_s = (since + 1) * kTick_s;
         in.vehicle.speed_mps = 8.0;  // the last received value is all the I/O layer has
       }},
      {"bad_counters", Expect::kCriticalStop, Fault::kCounterErrors, 0.05,
       [](int since, int, SupervisorInput& in, const Plant&) {
         in.bus.counter_errors_total = static_cast<std::uint64_t>(since + 1);
       }},
      {"bad_checksums", Expect::kCriticalStop, Fault::kChecksumErrors, 0.05,
       [](int since, int, SupervisorInput& in, const Plant&) {
         in.bus.checksum_errors_total = static_cast<std::uint64_t>(since + 1);
       }},
      {"heartbeat_loss", Expect::kCriticalStop, Fault::kHeartbeatLost, 0.22,
       [](int since, int, SupervisorInput& in, const Plant&) {
         in.bus.heartbeat_age_s = (since + 1) * kTick_s;
       }},
      {"speed_disagreement", Expect::kCriticalStop, Fault::kSpeedDisagreement, 0.22,
       [](int, int, SupervisorInput& in, const Plant&) { in.second_speed_mps *= 0.5; }},
      {"controller_nan", Expect::kCriticalStop, Fault::kControllerNonFinite, 2 * kTick_s,
       [](int, int, SupervisorInput&, const Plant&) {},
       [](int, ActuatorCommand& p) { p.accel_mps2 = std::nan(""); }},
      {"obstacle_inside_stop_distance", Expect::kEmergencyBrake, std::nullopt, kTick_s,
       [start = std::make_shared<double>(-1.0)](int since, int, SupervisorInput& in, const Plant& p) {
         if (since == 0) *start = p.distance_m;
         in.obstacle_distance_m = *start + 12.0 - p.distance_m;  // required at 8 m/s: 13.5 m
       }},
      {"operator_brake", Expect::kDisengage, std::nullopt, kTick_s,
       [](int since, int, SupervisorInput& in, const Plant&) { in.op.brake_pressed = since < 100; }},
      {"operator_cancel", Expect::kDisengage, std::nullopt, kTick_s,
       [](int since, int, SupervisorInput& in, const Plant&) { in.op.cancel = since < 3; }},
      {"operator_gas", Expect::kOverrideLongitudinal, std::nullopt, kTick_s,
       [](int since, int, SupervisorInput& in, const Plant&) { in.op.gas_pressed = since < 100; }},
      {"operator_steer", Expect::kOverrideLateral, std::nullopt, kTick_s,
       [](int since, int, SupervisorInput& in, const Plant&) {
         in.op.steer_torque_nm = since < 100 ? 3.0 : 0.0;
       }},
  };
}

void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.name; }

class SupFaultInjection : public ::testing::TestWithParam<FaultCase> {};

TEST_P(SupFaultInjection, EndsInASafeStateWithinItsBound) {
  const FaultCase& fc = GetParam();
  const SupervisorLimits limits;
  // Operator overrides happen at a random instant (fixed seed: reproducible).
  std::mt19937 rng(0x5eed);
  const int inject_at = kInjectTick + static_cast<int>(rng() % 200);

  Supervisor sup(limits);
  Plant plant;
  plant.speed_mps = 8.0;
  test::Injector script;
  script.inputs = [&](int k, SupervisorInput& in) {
    in.op.engage = k == 10;
    if (k >= inject_at) fc.inject(k - inject_at, k, in, plant);
  };
  script.proposal = [&](int k, ActuatorCommand& p) {
    if (k >= inject_at) fc.corrupt(k - inject_at, p);
  };
  const auto trace = test::run_loop(sup, plant, 0, kTotalTicks, script);
  ASSERT_EQ(trace[inject_at - 1].d.state, State::kEngaged) << "healthy before injection";
  const double v0 = trace[inject_at].true_speed_mps;

  // Reaction: the first tick at or after injection where the expected thing happens.
  const auto reacted = [&](const test::TraceRow& r) {
    switch (fc.expect) {
      case Expect::kSoftStop: return r.d.state == State::kSoftDisabling;
      case Expect::kCriticalStop: return r.d.state == State::kMinimalRiskStop;
      case Expect::kEmergencyBrake: return r.cmd.accel_mps2 == limits.accel.emergency_decel_mps2;
      case Expect::kDisengage: return r.d.state == State::kDisengaged;
      case Expect::kOverrideLongitudinal: return !r.d.longitudinal_active && r.d.lateral_active;
      case Expect::kOverrideLateral: return r.d.longitudinal_active && !r.d.lateral_active;
      case Expect::kTolerated: return false;
    }
    return false;
  };
  int reaction = -1;
  for (int k = inject_at; k < kTotalTicks && reaction < 0; ++k) {
    if (reacted(trace[k])) reaction = k;
  }

  // Every command inside the limits, always finite; never re-engaged after the reaction.
  for (int k = 0; k < kTotalTicks; ++k) {
    const auto& r = trace[k];
    ASSERT_TRUE(std::isfinite(r.cmd.accel_mps2) && std::isfinite(r.cmd.curvature_1pm)) << k;
    ASSERT_GE(r.cmd.accel_mps2, limits.accel.emergency_decel_mps2) << k;
    ASSERT_LE(r.cmd.accel_mps2, limits.accel.accel_max_mps2) << k;
    ASSERT_LE(std::abs(r.cmd.curvature_1pm), limits.speed.max_curvature_1pm) << k;
    const bool stop_case = fc.expect == Expect::kSoftStop || fc.expect == Expect::kCriticalStop;
    if (stop_case && reaction >= 0 && k >= reaction) {
      ASSERT_LE(r.cmd.accel_mps2, 0.0) << "no positive accel after the reaction, tick " << k;
      ASSERT_NE(r.d.state, State::kEngaged) << "no re-engage, tick " << k;
    }
  }

  const double reaction_s = reaction < 0 ? -1.0 : (reaction - inject_at) * kTick_s;
  double standstill_s = -1.0;
  for (int k = inject_at; k < kTotalTicks && standstill_s < 0; ++k) {
    if (trace[k].true_speed_mps <= limits.mrm.standstill_speed_mps) {
      standstill_s = (k - inject_at) * kTick_s;
    }
  }
  std::cout << "| " << fc.name << " | " << (fc.fault ? fault_name(*fc.fault) : "-") << " | "
            << reaction_s << " s (bound " << fc.detect_bound_s << ") | "
            << state_name(trace.back().d.state) << " | " << standstill_s << " s |\n";

  if (fc.expect == Expect::kTolerated) {
    for (int k = inject_at; k < kTotalTicks; ++k) {
      ASSERT_EQ(trace[k].d.state, State::kEngaged) << "tolerated glitch, tick " << k;
      ASSERT_FALSE(trace[k].d.faults.any()) << trace[k].d.faults.names();
    }
    return;
  }
  ASSERT_GE(reaction, 0) << "no reaction";
  EXPECT_LE(reaction_s, fc.detect_bound_s + 1e-9);
  if (fc.fault) {
    EXPECT_TRUE(trace[reaction].d.faults.test(*fc.fault)) << trace[reaction].d.faults.names();
  }

  const auto& last = trace.back();
  switch (fc.expect) {
    case Expect::kSoftStop:
    case Expect::kCriticalStop: {
      ASSERT_GE(standstill_s, 0.0) << "never stopped";
      EXPECT_LE(standstill_s, stop_bound_s(limits, fc.expect, fc.detect_bound_s, v0));
      // Safe end: disengaged at standstill, or still holding the brake (speed unknown).
      const bool holding = last.d.state == State::kMinimalRiskStop && last.cmd.accel_mps2 < 0.0;
      EXPECT_TRUE(last.d.state == State::kDisengaged || holding) << state_name(last.d.state);
      EXPECT_EQ(sup.counters().minimal_risk_stops, 1u);
      break;
    }
    case Expect::kEmergencyBrake: {
      // Stopped short of the obstacle without disengaging.
      const double obstacle_m = trace[inject_at].in.obstacle_distance_m;
      EXPECT_GT(last.in.obstacle_distance_m, 0.0) << "collision";
      EXPECT_LT(last.in.obstacle_distance_m, obstacle_m);
      EXPECT_LE(last.true_speed_mps, limits.mrm.standstill_speed_mps);
      EXPECT_LT(last.cmd.accel_mps2, 0.0) << "brake hold until the obstacle moves away";
      EXPECT_EQ(last.d.state, State::kEngaged);
      EXPECT_EQ(sup.counters().emergency_brakes, 1u);
      break;
    }
    case Expect::kDisengage:
      EXPECT_EQ(last.d.state, State::kDisengaged) << "no automatic re-engage";
      EXPECT_EQ(sup.counters().operator_takeovers, 1u);
      break;
    case Expect::kOverrideLongitudinal:
    case Expect::kOverrideLateral:
      EXPECT_EQ(trace[reaction].d.state, State::kOverriding);
      EXPECT_EQ(last.d.state, State::kEngaged) << "engagement resumes when released";
      break;
    case Expect::kTolerated:
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(SupMatrix, SupFaultInjection, ::testing::ValuesIn(matrix()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace sp::sup
