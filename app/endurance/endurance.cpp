#include "app/endurance/endurance.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "app/endurance/comfort.h"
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

/// The expert over the same seed: per-lap speed by arc length and lap times.
std::vector<std::pair<double, std::vector<double>>> expert_reference(const sim::Track& track, int laps,
                                                                     const sim::SimConfig& sc,
                                                                     const std::string& style) {
  sim::SimSession session(track, sc);
  sim::ExpertDriver expert(track, sim::driver_style(style));
  std::vector<std::pair<double, std::vector<double>>> out;
  Profile prof(track.length_m());
  while (static_cast<int>(out.size()) < laps) {
    const sim::StepResult r = session.step(expert.drive(session.ground_truth(), sc.physics_dt_s));
    prof.add(session.world().ego_s_m(), session.world().ego().speed_mps);
    if (r.lap_finished) {
      out.emplace_back(r.lap_finished->time_s(), prof.bins);
      prof = Profile(track.length_m());
    }
  }
  return out;
}

}  // namespace

rt::OperatorConfig endurance_operator() {
  rt::OperatorConfig op;
  op.expert_longitudinal = true;  // the safety driver drives when the system does not
  op.engage_at_s = 1.0;
  op.auto_engage_after_s = 3.0;
  op.takeover_after_s = 1.0;
  return op;
}

EnduranceResult run_endurance(const sim::Track& track, const EnduranceOptions& options) {
  const sim::SimConfig& sc = options.run.car.sim;
  sim::SimConfig reference_config = sc;
  reference_config.seed = options.run.seed;
  const auto reference = expert_reference(track, options.laps, reference_config, options.run.style);

  rt::SimRun run(track, options.run);
  EnduranceResult res;
  res.policy = run.policy_name();
  ComfortMeter run_comfort(sc.physics_dt_s), lap_comfort(sc.physics_dt_s);
  Profile prof(track.length_m());
  const auto decimate = static_cast<std::uint64_t>(0.1 / sc.physics_dt_s + 0.5);
  std::uint64_t ticks = 0, engaged_ticks = 0;
  std::vector<bool> stale;  // per watched message, over CAN
  if (run.can() != nullptr) res.can = CanLinkFigures{};
  double standing_s = 0.0, lap_standing_max_s = 0.0, lap_tracking_max_m = 0.0;
  run.loop().set_observer([&](const rt::TickRecord& r) {
    const auto& d = r.outputs->decision;
    const VehicleState& v = r.inputs->supervisor.vehicle;
    const double a = v.accel_mps2;
    const bool counted = d.longitudinal_active && !d.forced_accel_mps2;
    run_comfort.add(a, counted);
    lap_comfort.add(a, counted);
    prof.add(run.session().world().ego_s_m(), v.speed_mps);
    ++ticks;
    if (d.active) ++engaged_ticks;
    standing_s = (d.engaged && v.speed_mps < 0.1) ? standing_s + r.inputs->supervisor.dt_s : 0.0;
    lap_standing_max_s = std::max(lap_standing_max_s, standing_s);
    lap_tracking_max_m = std::max(lap_tracking_max_m, std::abs(d.tracking_offset_m));
    if (r.inputs->tick % decimate == 0)
      res.run.trajectory.push_back({r.inputs->supervisor.t_s, v.pose.x_m, v.pose.y_m, v.speed_mps});
    if (res.can && r.inputs->supervisor.t_s >= 1.0) {  // after the link has come up
      const can::BusHealth h = run.can()->app().health();
      stale.resize(h.messages.size(), false);
      for (std::size_t i = 0; i < h.messages.size(); ++i) {
        if (h.messages[i].timed_out && !stale[i]) ++res.can->timeouts;
        stale[i] = h.messages[i].timed_out;
      }
    }
    if (options.observer) options.observer(r);
  });
  double t_sum = 0.0, e_sum = 0.0;
  while (static_cast<int>(res.laps.size()) < options.laps) {
    run.tick();
    const sim::StepResult& step = run.car().last_step();
    if (!step.lap_finished) continue;
    LapMetrics m;
    m.record = *step.lap_finished;
    const auto& [expert_time, expert_bins] = reference[res.laps.size()];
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
    m.max_jerk_mps3 = lap_comfort.max_abs_jerk_mps3();
    m.interventions = m.record.count(sim::LapEvent::Kind::Intervention);
    m.emergency_brakes = m.record.count(sim::LapEvent::Kind::EmergencyBrake);
    m.takeovers = m.record.count(sim::LapEvent::Kind::Takeover);
    for (const auto& e : m.record.events)
      if (e.kind == sim::LapEvent::Kind::Intervention && e.detail.rfind("takeover_request", 0) == 0)
        ++m.takeover_requests;
    m.standing_engaged_s = lap_standing_max_s;
    res.max_standing_engaged_s = std::max(res.max_standing_engaged_s, lap_standing_max_s);
    lap_standing_max_s = 0.0;
    m.max_tracking_offset_m = lap_tracking_max_m;
    res.max_tracking_offset_m = std::max(res.max_tracking_offset_m, lap_tracking_max_m);
    lap_tracking_max_m = 0.0;
    t_sum += m.record.time_s();
    e_sum += expert_time;
    res.run.laps.push_back(m.record);
    res.laps.push_back(std::move(m));
    lap_comfort.clear_figures();
    prof = Profile(track.length_m());
    if (options.on_lap) options.on_lap(static_cast<int>(res.laps.size()), options.laps, res.run.laps.back());
  }
  res.accel_min_mps2 = run_comfort.min_accel_mps2();
  res.accel_max_mps2 = run_comfort.max_accel_mps2();
  res.jerk_p99_mps3 = run_comfort.jerk_percentile_mps3(99.0);
  res.lap_time_ratio = e_sum > 0 ? t_sum / e_sum : kNaN;
  if (res.can) {
    const can::BusHealth h = run.can()->app().health();
    for (const can::MessageHealth& m : h.messages) {
      res.can->counter_errors += m.counter_errors;
      res.can->checksum_errors += m.checksum_errors;
    }
    res.can->frames = run.can()->bus().frames_carried();
  }
  res.engaged_fraction = ticks > 0 ? static_cast<double>(engaged_ticks) / static_cast<double>(ticks) : 0.0;
  return res;
}

int EnduranceResult::takeover_requests() const {
  int n = 0;
  for (const LapMetrics& m : laps) n += m.takeover_requests;
  return n;
}

std::string endurance_table(const EnduranceResult& r) {
  std::string out =
      " lap   time_s  expert_s  valid  interv  ebrake  tor  takeov  stand_s  offset_m  speed_err_kph  max_jerk  events\n";
  char buf[256];
  for (const LapMetrics& m : r.laps) {
    std::string ev;
    for (const auto& e : m.record.events) {
      if (!ev.empty()) ev += ',';
      ev += sim::to_string(e.kind);
    }
    std::snprintf(buf, sizeof buf, "%4d  %7.2f  %8.2f  %5s  %6d  %6d  %3d  %6d  %7.1f  %8.2f  %13.2f  %8.2f  %s\n",
                  m.record.index, m.record.time_s(), m.expert_time_s, m.record.valid() ? "yes" : "NO",
                  m.interventions, m.emergency_brakes, m.takeover_requests, m.takeovers, m.standing_engaged_s, m.max_tracking_offset_m,
                  m.speed_error_mps * 3.6, m.max_jerk_mps3, ev.empty() ? "-" : ev.c_str());
    out += buf;
  }
  return out;
}

std::string endurance_json(const EnduranceResult& r, const sim::Track& track, std::uint64_t seed) {
  nlohmann::json j = nlohmann::json::parse(sim::summary_json(r.run, track.name(), seed, r.policy));
  using K = sim::LapEvent::Kind;
  j["interventions"] = r.run.count(K::Intervention);
  j["emergency_brakes"] = r.run.count(K::EmergencyBrake);
  j["takeovers"] = r.run.count(K::Takeover);
  j["stop_distance_violations"] = r.run.count(K::StopDistanceViolation);
  j["accel_min_mps2"] = r.accel_min_mps2;
  j["accel_max_mps2"] = r.accel_max_mps2;
  j["jerk_p99_mps3"] = r.jerk_p99_mps3;
  j["jerk_filter"] = "butterworth2 2 Hz on measured accel, backward difference";
  j["lap_time_ratio_vs_expert"] = r.lap_time_ratio;
  j["engaged_fraction"] = r.engaged_fraction;
  j["max_standing_engaged_s"] = r.max_standing_engaged_s;
  j["max_tracking_offset_m"] = r.max_tracking_offset_m;
  j["takeover_requests"] = r.takeover_requests();
  if (r.can) {
    j["can"] = {{"frames", r.can->frames},
                {"counter_errors", r.can->counter_errors},
                {"checksum_errors", r.can->checksum_errors},
                {"timeouts", r.can->timeouts}};
  }
  nlohmann::json laps = nlohmann::json::array();
  for (const LapMetrics& m : r.laps) {
    laps.push_back({{"lap", m.record.index},
                    {"time_s", m.record.time_s()},
                    {"expert_time_s", m.expert_time_s},
                    {"valid", m.record.valid()},
                    {"interventions", m.interventions},
                    {"emergency_brakes", m.emergency_brakes},
                    {"takeover_requests", m.takeover_requests},
                    {"takeovers", m.takeovers},
                    {"standing_engaged_s", m.standing_engaged_s},
                    {"max_tracking_offset_m", m.max_tracking_offset_m},
                    {"speed_error_mps", std::isfinite(m.speed_error_mps) ? nlohmann::json(m.speed_error_mps) : nlohmann::json()},
                    {"max_jerk_mps3", m.max_jerk_mps3}});
  }
  j["lap_metrics"] = laps;
  return j.dump(2);
}

}  // namespace sp::app
