// Shared test doubles for the supervisor tests: a healthy world as a pure function of the
// tick, a first-order longitudinal plant, and a closed loop that runs supervisor + a simple
// controller + plant over a scripted sequence of operator inputs and injected faults.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "supervisor/supervisor.h"

namespace sp::sup::test {

inline constexpr double kTick_s = 0.01;
inline constexpr int kCameraPeriodTicks = 5;  // 20 Hz

/// Camera frame of a healthy 20 Hz camera at this tick (sequence from 1, content changes).
inline FrameMeta camera_frame(int tick, int period_ticks = kCameraPeriodTicks) {
  const int seq = tick / period_ticks + 1;
  return FrameMeta{static_cast<std::uint64_t>(seq), (seq - 1) * period_ticks * kTick_s,
                   0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(seq)};
}

/// Everything healthy at this tick: fresh frame and network outputs, bus fine, sources agree.
inline SupervisorInput healthy_input(int tick, double speed_mps, double target_mps = 8.0) {
  SupervisorInput in;
  in.t_s = tick * kTick_s;
  in.dt_s = kTick_s;
  in.vehicle.speed_mps = speed_mps;
  in.second_speed_mps = speed_mps;
  in.frame = camera_frame(tick);
  in.nets = {target_mps, in.frame.stamp_s, 0.01, in.frame.stamp_s};
  return in;
}

/// Point-mass longitudinal plant with the sim's 0.3 s actuator lag (and, optionally, rolling
/// resistance while moving); speed never negative.
struct Plant {
  double speed_mps = 0.0;
  double achieved_mps2 = 0.0;
  double distance_m = 0.0;
  double resist_mps2 = 0.0;  ///< deceleration while moving, >= 0
  void step(double accel_cmd_mps2, double dt_s = kTick_s) {
    achieved_mps2 += (accel_cmd_mps2 - achieved_mps2) * (dt_s / 0.3);
    const double v0 = speed_mps;
    const double resist = v0 > 0.0 ? resist_mps2 : 0.0;
    speed_mps = std::max(0.0, speed_mps + (achieved_mps2 - resist) * dt_s);
    distance_m += 0.5 * (v0 + speed_mps) * dt_s;
  }
};

/// The proposal a sane controller would make: P on speed error, curvature passthrough.
inline ActuatorCommand simple_controller(const SupervisorDecision& d, double speed_mps) {
  const double a = std::clamp(0.8 * (d.target_speed_mps - speed_mps), d.accel.min_mps2 - 1.0,
                              d.accel.max_mps2 + 1.0);  // deliberately exceeds the interval
  return ActuatorCommand{a, d.target_curvature_1pm};
}

/// What the operator does with the pedals when the system does not command the axis.
inline double driver_accel_mps2(const OperatorInput& op) {
  if (op.brake_pressed) return -4.0;
  if (op.gas_pressed) return 1.0;
  return 0.0;
}

struct TraceRow {
  SupervisorInput in;
  SupervisorDecision d;
  ActuatorCommand proposed;
  ActuatorCommand cmd;
  State prev_state = State::kDisengaged;
  double true_speed_mps = 0.0;  ///< plant speed at the start of the tick
};

/// Fault injection / operator script: mutates the healthy input of a tick and, optionally,
/// the controller's proposal.
struct Injector {
  std::function<void(int tick, SupervisorInput& in)> inputs = [](int, SupervisorInput&) {};
  std::function<void(int tick, ActuatorCommand& proposed)> proposal = [](int, ActuatorCommand&) {};
};

/// Closed loop: supervisor -> controller -> gate -> plant, for `ticks` ticks.
inline std::vector<TraceRow> run_loop(Supervisor& sup, Plant& plant, int first_tick, int ticks,
                                      const Injector& inject) {
  std::vector<TraceRow> trace;
  trace.reserve(static_cast<std::size_t>(ticks));
  for (int k = first_tick; k < first_tick + ticks; ++k) {
    TraceRow row;
    row.true_speed_mps = plant.speed_mps;
    row.in = healthy_input(k, plant.speed_mps);
    inject.inputs(k, row.in);
    row.prev_state = sup.state();
    row.d = sup.step(row.in);
    row.proposed = simple_controller(row.d, plant.speed_mps);
    inject.proposal(k, row.proposed);
    row.cmd = sup.gate(row.d, row.proposed);
    plant.step(row.d.longitudinal_active ? row.cmd.accel_mps2 : driver_accel_mps2(row.in.op));
    trace.push_back(std::move(row));
  }
  return trace;
}

/// Steps a supervisor through healthy ticks and an engage press; returns the next tick.
inline int engage(Supervisor& sup, double speed_mps, int tick = 0) {
  for (int i = 0; i < 10; ++i, ++tick) sup.step(healthy_input(tick, speed_mps));
  SupervisorInput in = healthy_input(tick++, speed_mps);
  in.op.engage = true;
  sup.step(in);
  return tick;
}

}  // namespace sp::sup::test
