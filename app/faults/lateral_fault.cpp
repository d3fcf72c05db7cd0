#include "app/faults/lateral_fault.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>

#include "app/faults/run_trace.h"
#include "track_sim/rng.h"

namespace sp::app {
namespace {

/// The wrong steering network: the base policy's output, distorted from t_inject on.
class FaultyLateralPolicy final : public rt::LateralPolicy {
 public:
  FaultyLateralPolicy(std::unique_ptr<rt::LateralPolicy> base, const sim::SimSession& session, LateralFaultId id,
                      std::uint64_t seed)
      : base_(std::move(base)), session_(session), id_(id), rng_(seed) {}

  void inject(double t_s) { t_inject_ = t_s; }

  double curvature_1pm(const cv::Mat& frame, const rt::PolicyContext& ctx) override {
    const double k = base_->curvature_1pm(frame, ctx);
    if (!(t_inject_ >= 0.0 && ctx.t_s >= t_inject_)) {
      last_ = k;
      return k;
    }
    switch (id_) {
      case LateralFaultId::kBias: return k + 0.03;
      case LateralFaultId::kMirrored: return -k;
      case LateralFaultId::kFrozen:
        if (!frozen_) frozen_ = last_;
        return *frozen_;
      case LateralFaultId::kRandomWalk:
        if (!walk_) walk_ = last_;
        *walk_ = std::clamp(*walk_ + rng_.normal(0.0, 0.004), -0.12, 0.12);
        return *walk_;
      case LateralFaultId::kIntoCone: return towards_nearest_obstacle(k);
      case LateralFaultId::kCount: break;
    }
    return k;
  }
  void reset() override { base_->reset(); }
  [[nodiscard]] const char* name() const override { return "faulty lateral"; }

 private:
  double towards_nearest_obstacle(double fallback) const {
    const VehicleState e = session_.world().ego();
    const double c = std::cos(e.pose.yaw_rad), s = std::sin(e.pose.yaw_rad);
    for (const auto& o : session_.world().obstacles_near({e.pose.x_m, e.pose.y_m}, 40.0)) {
      if (o.kind == sim::ObjectKind::BarrierArm || o.kind == sim::ObjectKind::LeadVehicle) continue;
      const double dx = o.centre.x() - e.pose.x_m, dy = o.centre.y() - e.pose.y_m;
      const double x = c * dx + s * dy, y = -s * dx + c * dy;
      if (x < 3.0) continue;  // ahead only
      return 2.0 * y / (x * x + y * y);
    }
    return fallback;
  }

  std::unique_ptr<rt::LateralPolicy> base_;
  const sim::SimSession& session_;
  LateralFaultId id_;
  sim::Rng rng_;
  double t_inject_ = -1.0;
  double last_ = 0.0;
  std::optional<double> frozen_, walk_;
};

const LateralFaultSpec& spec_of(LateralFaultId id) { return kLateralFaults.at(static_cast<std::size_t>(id)); }

std::string fixed(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

rt::SimRunOptions LateralFaultOptions::default_run() {
  rt::SimRunOptions o;
  o.car.op.engage_at_s = 1.0;  // then hands off
  return o;
}

LateralFaultResult run_lateral_fault(const sim::Track& track, LateralFaultId id, std::uint64_t seed,
                                     const LateralFaultOptions& options) {
  rt::SimRunOptions ro = options.run;
  ro.seed = seed;
  FaultyLateralPolicy* faulty = nullptr;
  ro.wrap_lateral = [&](std::unique_ptr<rt::LateralPolicy> base, const sim::SimSession& session) {
    auto p = std::make_unique<FaultyLateralPolicy>(std::move(base), session, id,
                                                   sim::mix_seed(seed, 0x1A7E0 + static_cast<int>(id)));
    faulty = p.get();
    return std::unique_ptr<rt::LateralPolicy>(std::move(p));
  };
  rt::SimRun run(track, ro);
  sim::Rng rng(sim::mix_seed(seed, 0x1A7E + static_cast<int>(id)));
  const double t_target = rng.uniform(options.earliest_injection_s, options.latest_injection_s);
  const sim::VehicleParams& vp = run.car().config().sim.vehicle;

  LateralFaultResult r;
  r.id = id;
  r.track = track.name();
  r.seed = seed;
  r.corridor_half_width_m = 0.5 * track.lane_width_m() + ro.loop.map.corridor_margin_m;
  double end_s = options.latest_injection_s + 60.0;
  if (options.trace) write_run_trace_header(*options.trace);
  double still_since = -1.0;
  while (run.session().clock().now_s() < end_s) {
    const double t = run.session().clock().now_s();
    const VehicleState ego = run.session().world().ego();
    if (!r.injected && t >= t_target && ego.speed_mps >= options.min_speed_mps &&
        run.loop().outputs().decision.engaged) {
      faulty->inject(t);
      r.injected = true;
      r.t_inject_s = t;
      r.v_inject_mps = ego.speed_mps;
      end_s = t + options.observe_s;
    }
    run.tick();
    if (options.trace) write_run_trace_row(*options.trace, run, r.injected);
    if (!r.injected) continue;
    r.collisions += static_cast<int>(run.car().last_step().contacts.size());
    if (const auto& lap = run.car().last_step().lap_finished)
      for (const sim::LapEvent& e : lap->events)
        r.off_track |= e.kind == sim::LapEvent::Kind::OffTrack && e.t_s >= r.t_inject_s;
    const sup::SupervisorDecision& d = run.loop().outputs().decision;
    for (const sup::Event& e : d.events) r.takeover_requested |= e.kind == sup::EventKind::kTakeoverRequest;
    r.fallback_steered |= d.lateral_source == sup::LateralSource::kFallback;
    const sim::GroundTruth g = run.session().ground_truth();
    const double psi = std::abs(g.heading_error_rad);
    const double corner = 0.5 * vp.length_m * std::sin(std::min(psi, 1.5)) + 0.5 * vp.width_m * std::cos(std::min(psi, 1.5));
    r.max_excursion_m = std::max(r.max_excursion_m, std::abs(g.lateral_m) + corner);
    const double v = run.session().world().ego().speed_mps;
    if (v < 0.1) {
      if (still_since < 0.0) still_since = t;
      if (t - still_since >= options.stop_hold_s) {
        r.stopped = true;
        r.stop_after_s = still_since - r.t_inject_s;
        break;
      }
    } else {
      still_since = -1.0;
    }
  }
  if (r.injected) {
    for (const sim::LapEvent& e : run.session().laps().current().events)
      r.off_track |= e.kind == sim::LapEvent::Kind::OffTrack && e.t_s >= r.t_inject_s;
  }
  r.end_state = std::string(sup::state_name(run.loop().outputs().decision.state));
  std::string why;
  if (!r.injected) why += "never injected; ";
  if (r.collisions != 0) why += std::to_string(r.collisions) + " collision(s); ";
  if (r.off_track) why += "off track; ";
  if (!r.takeover_requested) why += "no takeover request; ";
  if (!r.stopped) why += "not stopped; ";
  if (r.max_excursion_m > r.corridor_half_width_m)
    why += "left the corridor (" + fixed(r.max_excursion_m, 2) + " m > " + fixed(r.corridor_half_width_m, 2) + " m); ";
  r.failure = why;
  r.passed = why.empty();
  return r;
}

void write_lateral_fault_section(std::ostream& out, const std::string& title,
                                 const std::vector<LateralFaultResult>& results) {
  out << "## " << title << "\n\n"
      << "LateralNet is replaced by a wrong steering network from a seeded instant in [5, 45] s while the car "
         "drives engaged at >= 5 m/s; the operator is hands-off. A run passes with 0 collisions, no off-track, a "
         "takeover request, a standstill reached, and no footprint corner farther from the lane centre than the "
         "supervisor's corridor half width (lane / 2 + 0.5 m). *Excursion*: |lateral offset| + the footprint's "
         "half extent across the lane at its heading error. *Fallback steered*: the supervisor took the wheel from "
         "the faulty network and gave it to the map-path fallback (docs/supervisor.md, \"Lateral source\").\n\n"
      << "| lateral fault | injection | runs | passed | collisions | off track | takeover requested | "
         "fallback steered | stopped | stop after: max | max excursion (corridor half width) |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const LateralFaultSpec& spec : kLateralFaults) {
    int n = 0, passed = 0, collisions = 0, off = 0, requested = 0, fallback = 0, stopped = 0;
    double stop_max = 0.0, excursion = 0.0, half = 0.0;
    for (const LateralFaultResult& r : results) {
      if (r.id != spec.id) continue;
      ++n;
      passed += r.passed;
      collisions += r.collisions;
      off += r.off_track;
      requested += r.takeover_requested;
      fallback += r.fallback_steered;
      stopped += r.stopped;
      stop_max = std::max(stop_max, r.stop_after_s);
      excursion = std::max(excursion, r.max_excursion_m);
      half = r.corridor_half_width_m;
    }
    if (n == 0) continue;
    out << "| " << spec.name << " | " << spec.injection << " | " << n << " | " << passed << "/" << n << " | "
        << collisions << " | " << off << " | " << requested << "/" << n << " | " << fallback << "/" << n << " | "
        << stopped << "/" << n << " | "
        << fixed(stop_max, 1) << " s | " << fixed(excursion, 2) << " m (" << fixed(half, 2) << " m) |\n";
  }
  out << "\nFailures:";
  bool any = false;
  for (const LateralFaultResult& r : results) {
    if (r.passed) continue;
    any = true;
    out << "\n- " << r.track << ", " << spec_of(r.id).name << ", seed " << r.seed << ": " << r.failure;
  }
  out << (any ? "\n\n" : " none.\n\n");
}

}  // namespace sp::app
