#include "track_sim/scenario.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace sp::sim {
namespace {

constexpr double kTriangleStopGap_m = 4.0;
constexpr double kTriangleMinLead_m = 30.0;   ///< only placed when the ego is this far before it
constexpr double kTriangleNearStop_m = 30.0;  ///< "stopped before it" means within this distance
constexpr double kTriangleMaxPresence_s = 60.0;
constexpr double kLeadFollowGap_m = 5.0;
constexpr double kLeadHalfLength_m = 2.1;
constexpr double kLeadStopDecel_mps2 = 1.5;

}  // namespace

const char* to_string(BarrierState s) {
  switch (s) {
    case BarrierState::Open: return "open";
    case BarrierState::Closing: return "closing";
    case BarrierState::Closed: return "closed";
    case BarrierState::Opening: return "opening";
  }
  return "?";
}

Scenario::Scenario(const Track& track, std::uint64_t seed)
    : track_(track),
      seed_(seed),
      barriers_(track.spec().barriers.size()),
      triangles_(track.spec().triangles.size()),
      leads_(track.spec().leads.size()) {}

void Scenario::begin_lap(int lap, World& world, double ego_s_m, double t_s) {
  Rng rng(mix_seed(seed_, static_cast<std::uint64_t>(lap)));
  const TrackSpec& spec = track_.spec();
  const Path& c = track_.centreline();
  plan_ = {};
  for (std::size_t i = 0; i < spec.barriers.size(); ++i) {
    const BarrierSpec& b = spec.barriers[i];
    LapPlan::BarrierPlan p;
    p.close = rng.bernoulli(b.close_probability);
    p.closed_s = rng.uniform(b.closed_min_s, b.closed_max_s);
    plan_.barriers.push_back(p);
    barriers_[i].decided = false;
  }
  for (std::size_t i = 0; i < spec.triangles.size(); ++i) {
    const TriangleSpec& t = spec.triangles[i];
    LapPlan::TrianglePlan p;
    p.present = rng.bernoulli(t.probability);
    p.wait_s = rng.uniform(t.wait_min_s, t.wait_max_s);
    const double ahead = c.wrap(t.s_m - ego_s_m);
    if (p.present && ahead > kTriangleMinLead_m) {
      world.place_triangle(i);
      triangles_[i] = {-1.0, t_s, p.wait_s};
    } else {
      p.present = false;
    }
    plan_.triangles.push_back(p);
  }
  for (std::size_t i = 0; i < spec.leads.size(); ++i) {
    const LeadVehicleSpec& l = spec.leads[i];
    LapPlan::LeadPlan p;
    p.present = rng.bernoulli(l.probability);
    p.speed_mps = kph_to_mps(rng.uniform(l.speed_min_kph, l.speed_max_kph));
    p.stop_duration_s = rng.uniform(l.stop_min_s, l.stop_max_s);
    plan_.leads.push_back(p);
    if (p.present && !world.lead_present()) {
      world.spawn_lead(ego_s_m + l.start_gap_m, p.speed_mps);
      leads_[i] = {true, -1.0, false};
    }
  }
}

void Scenario::toggle_barrier(std::size_t i) {
  BarrierRt& b = barriers_.at(i);
  const bool closed_now = b.state == BarrierState::Closed || b.state == BarrierState::Closing;
  b.manual = true;
  b.manual_closed = !closed_now;
}

void Scenario::drop_triangle(std::size_t i) {
  triangles_.at(i).placed_at_s = -1.0;  // placed on the next step, removed as usual
  plan_.triangles.resize(std::max(plan_.triangles.size(), i + 1));
  plan_.triangles[i].present = true;
  if (plan_.triangles[i].wait_s <= 0) plan_.triangles[i].wait_s = 5.0;
  triangles_[i].wait_s = plan_.triangles[i].wait_s;
}

void Scenario::step_barrier(std::size_t i, World& world, double t_s, double ego_s_m) {
  const BarrierSpec& spec = track_.spec().barriers[i];
  BarrierRt& b = barriers_[i];
  const double open = world.barrier_open_fraction(i);
  bool want_closed = false;
  if (b.manual) {
    want_closed = b.manual_closed;
  } else {
    switch (spec.policy) {
      case BarrierSpec::Policy::Open:
        break;
      case BarrierSpec::Policy::Schedule:
        for (const auto& w : spec.schedule)
          if (t_s >= w.close_at_s && t_s < w.open_at_s) want_closed = true;
        break;
      case BarrierSpec::Policy::Random: {
        const double ahead = track_.centreline().wrap(spec.s_m - ego_s_m);
        if (!b.decided && ahead <= spec.trigger_distance_m) {
          b.decided = true;
          // Too close to stop comfortably (e.g. the run started here): this lap stays open.
          if (ahead > 0.7 * spec.trigger_distance_m && i < plan_.barriers.size() &&
              plan_.barriers[i].close) {
            b.closed_since_s = -1.0;
            b.closed_for_s = plan_.barriers[i].closed_s;
            b.state = BarrierState::Closing;
          }
        }
        if (b.state == BarrierState::Closing || b.state == BarrierState::Closed) {
          want_closed = !(b.closed_since_s >= 0 && t_s - b.closed_since_s >= b.closed_for_s);
        }
        break;
      }
    }
  }
  world.set_barrier_target(i, want_closed ? 0.0 : 1.0);
  if (want_closed) {
    if (open <= 1e-3) {
      if (b.state != BarrierState::Closed) b.closed_since_s = t_s;
      b.state = BarrierState::Closed;
    } else {
      b.state = BarrierState::Closing;
    }
  } else {
    b.state = open >= 1.0 - 1e-3 ? BarrierState::Open : BarrierState::Opening;
  }
}

void Scenario::step(World& world, double t_s, double ego_s_m, double ego_speed_mps) {
  const TrackSpec& spec = track_.spec();
  const Path& c = track_.centreline();
  for (std::size_t i = 0; i < spec.barriers.size(); ++i) step_barrier(i, world, t_s, ego_s_m);

  for (std::size_t i = 0; i < spec.triangles.size(); ++i) {
    TriangleRt& t = triangles_[i];
    if (t.placed_at_s < 0 && i < plan_.triangles.size() && plan_.triangles[i].present &&
        !world.triangle_present(i)) {
      world.place_triangle(i);
      t.placed_at_s = t_s;
      t.stopped_since_s = -1.0;
    }
    if (!world.triangle_present(i)) continue;
    const double ahead = c.forward_distance(ego_s_m, spec.triangles[i].s_m);
    const bool stopped_before = ego_speed_mps < 0.1 && ahead > 0 && ahead < kTriangleNearStop_m;
    if (stopped_before && t.stopped_since_s < 0) t.stopped_since_s = t_s;
    const bool waited = t.stopped_since_s >= 0 && t_s - t.stopped_since_s >= t.wait_s;
    if (waited || t_s - t.placed_at_s > kTriangleMaxPresence_s) {
      world.remove_triangle(i);
      plan_.triangles[i].present = false;
    }
  }

  for (std::size_t i = 0; i < spec.leads.size(); ++i) {
    const LeadVehicleSpec& l = spec.leads[i];
    LeadRt& rt = leads_[i];
    if (!rt.active || !world.lead_present()) continue;
    const double s = world.lead_s_m();
    const double leave = l.leave_s_m >= 0 ? l.leave_s_m : track_.length_m() - 5.0;
    if (std::abs(c.forward_distance(s, leave)) < 1.0) {
      world.despawn_lead();
      rt.active = false;
      continue;
    }
    double target = plan_.leads[i].speed_mps;
    if (l.stop_s_m >= 0 && !rt.stop_done) {
      const double to_stop = c.forward_distance(s, l.stop_s_m);
      const double v = world.lead_speed_mps();
      if (to_stop > 0 && to_stop < v * v / (2 * kLeadStopDecel_mps2) + 1.0) target = 0.0;
      if (to_stop <= 0 && to_stop > -5.0) target = 0.0;
      if (target == 0.0 && v < 0.05) {
        if (rt.stop_started_s < 0) rt.stop_started_s = t_s;
        if (t_s - rt.stop_started_s >= plan_.leads[i].stop_duration_s) {
          rt.stop_done = true;
          target = plan_.leads[i].speed_mps;
        }
      }
    }
    world.set_lead_speed(target);
  }
}

std::vector<Hazard> Scenario::hazards(const World& world) const {
  std::vector<Hazard> out;
  const TrackSpec& spec = track_.spec();
  for (std::size_t i = 0; i < spec.barriers.size(); ++i)
    if (barriers_[i].state != BarrierState::Open)
      out.push_back({Hazard::Kind::Barrier, spec.barriers[i].s_m, 0.0, spec.barriers[i].stop_gap_m});
  for (std::size_t i = 0; i < spec.triangles.size(); ++i)
    if (world.triangle_present(i))
      out.push_back({Hazard::Kind::Triangle, spec.triangles[i].s_m - 0.3, 0.0, kTriangleStopGap_m});
  if (world.lead_present())
    out.push_back({Hazard::Kind::LeadVehicle, world.lead_s_m() - kLeadHalfLength_m,
                   world.lead_speed_mps(), kLeadFollowGap_m});
  return out;
}

}  // namespace sp::sim
