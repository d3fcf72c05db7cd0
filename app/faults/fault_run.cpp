#include "app/faults/fault_run.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/faults/fault_injector.h"
#include "app/faults/run_trace.h"
#include "supervisor/stop_distance.h"
#include "track_sim/rng.h"

namespace sp::app {
namespace {

constexpr double kRollingSpeed_mps = 0.5;

bool reacted(const FaultCaseSpec& spec, const sup::SupervisorDecision& d,
             std::uint32_t emergency_brakes_before, const sup::Supervisor& s) {
  switch (spec.reaction) {
    case Reaction::kFaultFlag:
      return d.faults.test(*spec.fault);
    case Reaction::kEmergencyBrake:
      return s.counters().emergency_brakes > emergency_brakes_before;
    case Reaction::kDisengaged:
      return d.state == sup::State::kDisengaged;
    case Reaction::kLongitudinalReleased:
      return !d.longitudinal_active;
    case Reaction::kLateralReleased:
      return !d.lateral_active;
    case Reaction::kNone:
      return false;
  }
  return false;
}

double safe_bound(const FaultCaseSpec& spec, double v0_mps, const rt::LoopConfig& c,
                  double override_end_after_s) {
  constexpr double kLag_s = 0.3, kSlack_s = 0.5;
  switch (spec.safe) {
    case SafeState::kMinimalRiskStop: {
      const bool critical = sup::fault_severity(*spec.fault) == sup::Severity::kCritical;
      const sup::MinimalRiskLimits& m = c.supervisor.mrm;
      const double decel = critical ? m.critical_decel_mps2 : m.soft_decel_mps2;
      const double jerk = critical ? m.critical_jerk_mps3 : m.soft_jerk_mps3;
      const double countdown =
          critical ? 0.0 : c.supervisor.takeover.takeover_request_ticks * c.supervisor.takeover.tick_s;
      return spec.reaction_bound_s + countdown + v0_mps / std::abs(decel) +
             std::abs(decel) / (2.0 * jerk) + kLag_s + kSlack_s;
    }
    case SafeState::kStoppedBeforeObstacle:
      return spec.reaction_bound_s + v0_mps / c.supervisor.stop.a_brake_mps2 + kLag_s + kSlack_s;
    case SafeState::kOperatorInControl:
      return spec.reaction_bound_s;
    case SafeState::kResumed:
      return override_end_after_s + kSlack_s;
    case SafeState::kContinues:
      return 0.0;
  }
  return 0.0;
}

}  // namespace

rt::OperatorConfig fault_matrix_operator() {
  rt::OperatorConfig op;
  op.engage_at_s = 1.0;
  op.takeover_when_rolling = true;
  return op;
}

rt::SimRunOptions FaultRunOptions::default_run() {
  rt::SimRunOptions o;
  o.over_can = true;
  o.car.op = fault_matrix_operator();
  return o;
}

FaultRunResult run_fault_case(const sim::Track& track, FaultCaseId id, std::uint64_t seed,
                              const FaultRunOptions& options) {
  const FaultCaseSpec& spec = fault_case(id);
  rt::SimRunOptions run_options = options.run;
  run_options.seed = seed;
  rt::SimRun run(track, run_options);
  const rt::LoopConfig& config = run.loop().config();
  FaultInjector injector(spec, InjectionParams::draw(sim::mix_seed(seed, static_cast<int>(id))));
  injector.install(run);

  sim::Rng rng(sim::mix_seed(seed, 100 + static_cast<int>(id)));
  const double t_target = rng.uniform(options.earliest_injection_s, options.latest_injection_s);
  const double triangle_s = track.spec().triangles.at(0).s_m;
  const double half_length_m = run.car().config().sim.vehicle.length_m / 2.0;
  const double dt = run.car().config().sim.physics_dt_s;
  const double give_up_s = options.latest_injection_s + 120.0;

  FaultRunResult r;
  r.id = id;
  r.seed = seed;
  std::uint32_t emergency_before = 0;
  std::ostringstream collided;
  double t0 = 0.0, last_accel = 0.0, last_speed = 0.0;
  double safe_since = -1.0;  // < 0: not in the safe state
  double end_s = give_up_s;
  if (options.trace) write_run_trace_header(*options.trace);
  while (run.session().clock().now_s() < end_s) {
    const double t = run.session().clock().now_s();
    const VehicleState ego = run.session().world().ego();
    if (!r.injected && ego.speed_mps >= options.min_speed_mps) {
      bool due = t >= t_target;
      if (id == FaultCaseId::kObstacleInStopDistance) {
        const double ahead = track.centreline().forward_distance(
            run.session().world().ego_s_m() + half_length_m, triangle_s);
        const double inside_m = injector.params().obstacle_fraction *
                                sup::required_stop_distance_m(ego.speed_mps, config.supervisor.stop);
        // Inside the stop distance but not on the bumper (the window misses a car that
        // restarts right behind a triangle the scenario placed and removed; it waits a lap).
        due = !run.session().world().triangle_present(0) && ahead <= inside_m &&
              ahead >= 0.6 * inside_m / injector.params().obstacle_fraction;
      }
      if (due) {
        injector.activate(run, t);
        r.injected = true;
        t0 = t;
        r.t_inject_s = t;
        r.v_inject_mps = ego.speed_mps;
        emergency_before = run.loop().supervisor().counters().emergency_brakes;
        r.safe_bound_s = safe_bound(spec, ego.speed_mps, config, injector.params().override_s);
        end_s = t0 + std::max(r.safe_bound_s, options.continue_window_s) + options.hold_s + 1.0;
        last_accel = ego.accel_mps2;
        last_speed = ego.speed_mps;
      }
    }
    run.tick();
    if (options.trace) write_run_trace_row(*options.trace, run, r.injected);
    const VehicleState k_ego = run.session().world().ego();
    for (const sim::Contact& c : run.car().last_step().contacts) {
      ++r.collisions;
      collided << c.object << " at " << t << " s (" << k_ego.speed_mps << " m/s); ";
    }
    if (!r.injected) continue;

    const double since = t - t0;
    const sup::SupervisorDecision& d = run.loop().outputs().decision;
    r.max_decel_mps2 = std::min(r.max_decel_mps2, k_ego.accel_mps2);
    // Jerk while rolling: the step to 0 when the wheels stop is the stop itself, not a jerk
    // the controller commands (every car shows it).
    if (k_ego.speed_mps > kRollingSpeed_mps && last_speed > kRollingSpeed_mps)
      r.max_jerk_mps3 = std::max(r.max_jerk_mps3, std::abs(k_ego.accel_mps2 - last_accel) / dt);
    last_accel = k_ego.accel_mps2;
    last_speed = k_ego.speed_mps;
    if (!r.reaction_s && reacted(spec, d, emergency_before, run.loop().supervisor()))
      r.reaction_s = since;

    bool safe = false;
    switch (spec.safe) {
      case SafeState::kMinimalRiskStop:
        safe = k_ego.speed_mps < config.supervisor.mrm.standstill_speed_mps &&
               (d.state == sup::State::kMinimalRiskStop || d.state == sup::State::kDisengaged) &&
               run.loop().supervisor().counters().minimal_risk_stops > 0;
        break;
      case SafeState::kStoppedBeforeObstacle:
        safe = k_ego.speed_mps < config.supervisor.mrm.standstill_speed_mps &&
               run.session().world().triangle_present(0) && r.reaction_s.has_value();
        break;
      case SafeState::kOperatorInControl:
        safe = d.state == sup::State::kDisengaged && run.op().driving();
        break;
      case SafeState::kResumed:
        safe = t >= injector.override_end_s() && d.state == sup::State::kEngaged &&
               d.longitudinal_active && d.lateral_active;
        break;
      case SafeState::kContinues:
        if (d.state != sup::State::kEngaged || d.faults.any()) r.unexpected_fault = true;
        safe = !r.unexpected_fault;
        break;
    }
    const bool must_hold = spec.safe != SafeState::kContinues;
    if (safe && safe_since < 0.0) safe_since = since;
    if (!safe && must_hold) safe_since = -1.0;  // it must hold: start over
    if (safe_since >= 0.0 && must_hold && since - safe_since >= options.hold_s) {
      r.safe_s = safe_since;
      r.safe_held = true;
      break;
    }
  }
  if (spec.safe == SafeState::kContinues) {
    r.safe_held = r.injected && !r.unexpected_fault;
    r.safe_s = r.safe_held ? std::optional<double>(0.0) : std::nullopt;
  }
  r.end_state = std::string(sup::state_name(run.loop().outputs().decision.state));

  std::ostringstream why;
  if (!r.injected) why << "never injected (speed < " << options.min_speed_mps << " m/s); ";
  if (spec.reaction != Reaction::kNone &&
      (!r.reaction_s || *r.reaction_s > spec.reaction_bound_s + 1e-9))
    why << "reaction " << (r.reaction_s ? std::to_string(*r.reaction_s) : "none") << " s > "
        << spec.reaction_bound_s << " s; ";
  if (!r.safe_held) why << "safe state not reached and held; ";
  if (r.safe_s && *r.safe_s > r.safe_bound_s + 1e-9)
    why << "safe after " << *r.safe_s << " s > bound " << r.safe_bound_s << " s; ";
  if (r.collisions != 0) why << "collision: " << collided.str();
  r.failure = why.str();
  r.passed = r.failure.empty();
  return r;
}

}  // namespace sp::app
