#include "app/endurance/endurance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "nets/dataset/stop_segmenter.h"
#include "track_sim/expert_driver.h"

namespace sp::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Profile {
  std::vector<double> bins;
  explicit Profile(double length_m) : bins(static_cast<std::size_t>(std::ceil(length_m)) + 1, kNaN) {}
  void add(double s_m, double v) {
    const auto i = static_cast<std::size_t>(std::max(0.0, s_m));
    if (i < bins.size()) bins[i] = v;
  }
};

/// The expert on lap `lap` of the same seed, as its own episode: lap time and speed by arc length.
std::pair<double, std::vector<double>> expert_lap(const sim::Track& track, sim::SimConfig sc, int lap,
                                                  const std::string& style) {
  sc.first_lap = lap;
  sim::SimSession session(track, sc);
  sim::ExpertDriver expert(track, sim::driver_style(style));
  Profile prof(track.length_m());
  for (;;) {
    const sim::StepResult r = session.step(expert.drive(session.ground_truth(), sc.physics_dt_s));
    prof.add(session.world().ego_s_m(), session.world().ego().speed_mps);
    if (r.lap_finished) return {r.lap_finished->time_s(), prof.bins};
  }
}

/// Whether the expert, in the state it was last fed, would be at rest here or stopping for a
/// hazard: it wants (almost) no speed, or a closed barrier, a triangle or a lead car binds its
/// speed with the stop point close ahead (a stop a few metres short of the expert's is the
/// same stop, not a phantom one).
bool expert_would_stop(const sim::ExpertDriver& expert) {
  constexpr double kStanding_mps = 1.0;
  constexpr double kStopPointWithin_m = 10.0;
  return expert.target_speed_mps() < kStanding_mps ||
         (!expert.stop_cause().empty() && expert.stop_distance_m() < kStopPointWithin_m);
}

/// Lap `lap` of the run as an episode: a fresh run from the standing start of that lap.
LapMetrics drive_lap(const sim::Track& track, const EnduranceOptions& options, int lap, std::string& policy) {
  rt::SimRunOptions ro = options.run;
  ro.car.sim.first_lap = lap;
  const sim::SimConfig& sc = ro.car.sim;
  rt::SimRun run(track, ro);
  policy = run.policy_name();
  LapMetrics m;
  ComfortMeter comfort(sc.physics_dt_s);
  Profile prof(track.length_m());
  std::vector<bool> stale;  // per watched message, over CAN
  if (run.can() != nullptr) m.can = CanLinkFigures{};
  double standing_s = 0.0;
  // The expert shadows the lap: fed the ground truth before every tick, its commands not
  // executed; a stop it has no cause for is the system's own.
  sim::ExpertDriver shadow(track, sim::driver_style(ro.style), sc.vehicle);
  data::StopSegmenter stops;
  double expert_stopping_t = -std::numeric_limits<double>::infinity();  // when it last would stop here
  run.loop().set_observer([&](const rt::TickRecord& r) {
    const auto& d = r.outputs->decision;
    const VehicleState& v = r.inputs->supervisor.vehicle;
    comfort.add(v.accel_mps2, d.longitudinal_active && !d.forced_accel_mps2);
    const double t = r.inputs->supervisor.t_s;
    if (expert_would_stop(shadow)) expert_stopping_t = t;
    if (stops.update(v.speed_mps) == data::StopSegmenter::Event::CameToRest && d.longitudinal_active &&
        !d.forced_accel_mps2 && t - expert_stopping_t > kUnexplainedStopLag_s)
      m.unexplained_stops.push_back({t, run.session().world().ego_s_m(), t - expert_stopping_t});
    prof.add(run.session().world().ego_s_m(), v.speed_mps);
    ++m.ticks;
    if (d.active) ++m.engaged_ticks;
    standing_s = (d.engaged && v.speed_mps < 0.1) ? standing_s + r.inputs->supervisor.dt_s : 0.0;
    m.standing_engaged_s = std::max(m.standing_engaged_s, standing_s);
    m.max_tracking_offset_m = std::max(m.max_tracking_offset_m, std::abs(d.tracking_offset_m));
    m.max_sustained_offset_m = std::max(m.max_sustained_offset_m, std::abs(d.sustained_offset_m));
    if (m.can && r.inputs->supervisor.t_s >= 1.0) {  // after the link has come up
      const can::BusHealth h = run.can()->app().health();
      stale.resize(h.messages.size(), false);
      for (std::size_t i = 0; i < h.messages.size(); ++i) {
        if (h.messages[i].timed_out && !stale[i]) ++m.can->timeouts;
        stale[i] = h.messages[i].timed_out;
      }
    }
    if (options.observer) options.observer(r);
  });
  for (;;) {
    shadow.drive(run.session().ground_truth(), sc.physics_dt_s);
    run.tick();
    if (const auto& done = run.car().last_step().lap_finished) {
      m.record = *done;
      break;
    }
  }
  sim::SimConfig expert_config = sc;
  expert_config.seed = ro.seed;  // SimRun replaces car.sim.seed by the run's seed
  const auto [expert_time, expert_bins] = expert_lap(track, expert_config, lap, ro.style);
  m.expert_time_s = expert_time;
  m.speed_by_s_mps = prof.bins;
  m.expert_by_s_mps = expert_bins;
  double err = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < prof.bins.size(); ++i) {
    if (std::isnan(prof.bins[i]) || std::isnan(expert_bins[i])) continue;
    err += std::abs(prof.bins[i] - expert_bins[i]);
    ++n;
  }
  m.speed_error_mps = n > 0 ? err / n : kNaN;
  m.max_jerk_mps3 = comfort.max_abs_jerk_mps3();
  m.jerk = comfort.jerk();
  m.accel_min_mps2 = comfort.min_accel_mps2();
  m.accel_max_mps2 = comfort.max_accel_mps2();
  m.interventions = m.record.count(sim::LapEvent::Kind::Intervention);
  m.emergency_brakes = m.record.count(sim::LapEvent::Kind::EmergencyBrake);
  m.takeovers = m.record.count(sim::LapEvent::Kind::Takeover);
  for (const auto& e : m.record.events)
    if (e.kind == sim::LapEvent::Kind::Intervention && e.detail.rfind("takeover_request", 0) == 0)
      ++m.takeover_requests;
  if (m.can) {
    const can::BusHealth h = run.can()->app().health();
    for (const can::MessageHealth& mh : h.messages) {
      m.can->counter_errors += mh.counter_errors;
      m.can->checksum_errors += mh.checksum_errors;
    }
    m.can->frames = run.can()->bus().frames_carried();
  }
  return m;
}

}  // namespace

EnduranceShard EnduranceShard::parse(const std::string& text) {
  EnduranceShard s;
  const auto slash = text.find('/');
  std::size_t used_i = 0, used_n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no '/'");
    s.index = std::stoi(text.substr(0, slash), &used_i);
    s.count = std::stoi(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    throw std::invalid_argument("shard '" + text + "': expected I/N with 1 <= I <= N, e.g. 2/4");
  }
  if (used_i != slash || used_n != text.size() - slash - 1 || s.count < 1 || s.index < 1 || s.index > s.count)
    throw std::invalid_argument("shard '" + text + "': expected I/N with 1 <= I <= N, e.g. 2/4");
  return s;
}

EnduranceResult run_endurance(const sim::Track& track, const EnduranceOptions& options) {
  if (options.laps < 1) throw std::invalid_argument("endurance: laps must be >= 1");
  if (options.shard.count < 1 || options.shard.index < 1 || options.shard.index > options.shard.count)
    throw std::invalid_argument("endurance: bad shard");
  EnduranceResult res;
  res.track = track.name();
  res.seed = options.run.seed;
  res.over_can = options.run.over_can;
  res.laps_total = options.laps;
  res.shard = options.shard;
  const int mine = options.laps >= options.shard.index ? (options.laps - options.shard.index) / options.shard.count + 1 : 0;
  for (int lap = options.shard.index; lap <= options.laps; lap += options.shard.count) {
    res.laps.push_back(drive_lap(track, options, lap, res.policy));
    if (options.on_lap) options.on_lap(static_cast<int>(res.laps.size()), mine, res.laps.back().record);
  }
  if (res.policy.empty()) res.policy = rt::SimRun(track, options.run).policy_name();
  summarize(res);
  return res;
}

void summarize(EnduranceResult& r) {
  std::sort(r.laps.begin(), r.laps.end(),
            [](const LapMetrics& a, const LapMetrics& b) { return a.record.index < b.record.index; });
  r.run.laps.clear();
  JerkHistogram jerk;
  double t_sum = 0.0, e_sum = 0.0;
  std::uint64_t ticks = 0, engaged = 0;
  bool accel_seen = false;
  r.accel_min_mps2 = r.accel_max_mps2 = 0.0;
  r.max_standing_engaged_s = r.max_tracking_offset_m = r.max_sustained_offset_m = 0.0;
  r.can.reset();
  for (const LapMetrics& m : r.laps) {
    r.run.laps.push_back(m.record);
    jerk.merge(m.jerk);
    t_sum += m.record.time_s();
    e_sum += m.expert_time_s;
    ticks += m.ticks;
    engaged += m.engaged_ticks;
    if (m.jerk.count() > 0) {
      r.accel_min_mps2 = accel_seen ? std::min(r.accel_min_mps2, m.accel_min_mps2) : m.accel_min_mps2;
      r.accel_max_mps2 = accel_seen ? std::max(r.accel_max_mps2, m.accel_max_mps2) : m.accel_max_mps2;
      accel_seen = true;
    }
    r.max_standing_engaged_s = std::max(r.max_standing_engaged_s, m.standing_engaged_s);
    r.max_tracking_offset_m = std::max(r.max_tracking_offset_m, m.max_tracking_offset_m);
    r.max_sustained_offset_m = std::max(r.max_sustained_offset_m, m.max_sustained_offset_m);
    if (m.can) {
      if (!r.can) r.can = CanLinkFigures{};
      r.can->frames += m.can->frames;
      r.can->counter_errors += m.can->counter_errors;
      r.can->checksum_errors += m.can->checksum_errors;
      r.can->timeouts += m.can->timeouts;
    }
  }
  r.jerk_p99_mps3 = jerk.percentile_mps3(99.0);
  r.lap_time_ratio = e_sum > 0 ? t_sum / e_sum : kNaN;
  r.engaged_fraction = ticks > 0 ? static_cast<double>(engaged) / static_cast<double>(ticks) : 0.0;
}

EnduranceResult merge_endurance(const std::vector<EnduranceResult>& shards, const std::vector<std::string>& names) {
  if (shards.empty()) throw std::invalid_argument("endurance merge: no summaries");
  const auto name = [&](std::size_t i) { return i < names.size() ? names[i] : "summary #" + std::to_string(i + 1); };
  const EnduranceResult& first = shards.front();
  EnduranceResult out;
  out.track = first.track;
  out.seed = first.seed;
  out.policy = first.policy;
  out.over_can = first.over_can;
  out.laps_total = first.laps_total;
  std::map<int, std::size_t> owner;
  for (std::size_t i = 0; i < shards.size(); ++i) {
    const EnduranceResult& s = shards[i];
    const auto differs = [&](const std::string& what, const std::string& a, const std::string& b) {
      throw std::invalid_argument("endurance merge: " + name(i) + " is another run: " + what + " " + b + ", " +
                                  name(0) + " has " + a);
    };
    if (s.track != first.track) differs("track", first.track, s.track);
    if (s.seed != first.seed) differs("seed", std::to_string(first.seed), std::to_string(s.seed));
    if (s.policy != first.policy) differs("policy", first.policy, s.policy);
    if (s.over_can != first.over_can) differs("over_can", first.over_can ? "true" : "false", s.over_can ? "true" : "false");
    if (s.laps_total != first.laps_total)
      differs("laps", std::to_string(first.laps_total), std::to_string(s.laps_total));
    for (const LapMetrics& m : s.laps) {
      const auto [it, fresh] = owner.emplace(m.record.index, i);
      if (!fresh)
        throw std::invalid_argument("endurance merge: lap " + std::to_string(m.record.index) + " is in both " +
                                    name(it->second) + " and " + name(i));
      out.laps.push_back(m);
    }
  }
  for (int lap = 1; lap <= out.laps_total; ++lap)
    if (owner.count(lap) == 0)
      throw std::invalid_argument("endurance merge: lap " + std::to_string(lap) + " of " +
                                  std::to_string(out.laps_total) + " is in none of the summaries");
  summarize(out);
  return out;
}

int EnduranceResult::takeover_requests() const {
  int n = 0;
  for (const LapMetrics& m : laps) n += m.takeover_requests;
  return n;
}

int EnduranceResult::unexplained_stops() const {
  int n = 0;
  for (const LapMetrics& m : laps) n += static_cast<int>(m.unexplained_stops.size());
  return n;
}

std::string endurance_table(const EnduranceResult& r) {
  std::string out =
      " lap   time_s  expert_s  valid  interv  ebrake  tor  takeov  unexpl  stand_s  offset_m  speed_err_kph  max_jerk  events\n";
  char buf[256];
  for (const LapMetrics& m : r.laps) {
    std::string ev;
    for (const auto& e : m.record.events) {
      if (!ev.empty()) ev += ',';
      ev += sim::to_string(e.kind);
    }
    std::snprintf(buf, sizeof buf, "%4d  %7.2f  %8.2f  %5s  %6d  %6d  %3d  %6d  %6zu  %7.1f  %8.2f  %13.2f  %8.2f  %s\n",
                  m.record.index, m.record.time_s(), m.expert_time_s, m.record.valid() ? "yes" : "NO",
                  m.interventions, m.emergency_brakes, m.takeover_requests, m.takeovers, m.unexplained_stops.size(),
                  m.standing_engaged_s, m.max_tracking_offset_m,
                  m.speed_error_mps * 3.6, m.max_jerk_mps3, ev.empty() ? "-" : ev.c_str());
    out += buf;
  }
  return out;
}

SuiteTotals suite_totals(const std::vector<EnduranceResult>& tracks) {
  using K = sim::LapEvent::Kind;
  SuiteTotals t;
  std::uint64_t ticks = 0, engaged = 0;
  for (const EnduranceResult& r : tracks) {
    ++t.tracks;
    t.laps += static_cast<int>(r.laps.size());
    t.laps_failed += r.run.laps_failed();
    t.collisions += r.run.count(K::Collision);
    t.off_track += r.run.count(K::OffTrack);
    t.barrier_violations += r.run.count(K::BarrierViolation);
    t.timeouts += r.run.count(K::Timeout);
    t.emergency_brakes += r.run.count(K::EmergencyBrake);
    t.takeover_requests += r.takeover_requests();
    t.takeovers += r.run.count(K::Takeover);
    t.unexplained_stops += r.unexplained_stops();
    for (const LapMetrics& m : r.laps) ticks += m.ticks, engaged += m.engaged_ticks;
  }
  t.engaged_fraction = ticks > 0 ? static_cast<double>(engaged) / static_cast<double>(ticks) : 0.0;
  return t;
}

std::vector<EnduranceResult> merge_endurance_files(const std::vector<std::vector<EnduranceResult>>& files,
                                                   const std::vector<std::string>& names) {
  std::vector<std::string> order;
  std::map<std::string, std::pair<std::vector<EnduranceResult>, std::vector<std::string>>> by_track;
  for (std::size_t f = 0; f < files.size(); ++f) {
    for (const EnduranceResult& r : files[f]) {
      auto& [results, from] = by_track[r.track];
      if (results.empty()) order.push_back(r.track);
      results.push_back(r);
      from.push_back((f < names.size() ? names[f] : "summary #" + std::to_string(f + 1)) +
                     (files[f].size() > 1 ? " (" + r.track + ")" : ""));
    }
  }
  std::vector<EnduranceResult> out;
  for (const std::string& t : order) out.push_back(merge_endurance(by_track[t].first, by_track[t].second));
  return out;
}

}  // namespace sp::app
