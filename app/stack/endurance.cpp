#include "app/stack/endurance.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "app/stack/comfort.h"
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

EnduranceResult run_endurance(const sim::Track& track, const EnduranceOptions& options) {
  sim::SimConfig sc;
  sc.seed = options.seed;
  const auto reference = expert_reference(track, options.laps, sc, options.stack.style);

  DrivingStack stack(track, sc, options.config, make_parts(track, options.stack));
  EnduranceResult res;
  res.policy = options.stack.policy;
  if (!options.stack.lateral_net) res.policy += " (lateral: oracle)";
  if (!options.stack.speed_net) res.policy += " (speed: oracle)";
  ComfortMeter run_comfort(sc.physics_dt_s), lap_comfort(sc.physics_dt_s);
  Profile prof(track.length_m());
  const auto decimate = static_cast<std::uint64_t>(0.1 / sc.physics_dt_s + 0.5);
  stack.set_observer([&](const TickRecord& r) {
    const auto& d = r.outputs->decision;
    const double a = r.inputs->supervisor.vehicle.accel_mps2;
    const bool counted = d.longitudinal_active && !d.forced_accel_mps2;
    run_comfort.add(a, counted);
    lap_comfort.add(a, counted);
    prof.add(r.ego_s_m, r.inputs->supervisor.vehicle.speed_mps);
    if (r.inputs->tick % decimate == 0) {
      const VehicleState& v = r.inputs->supervisor.vehicle;
      res.run.trajectory.push_back({r.inputs->supervisor.t_s, v.pose.x_m, v.pose.y_m, v.speed_mps});
    }
    if (options.observer) options.observer(r);
  });
  double t_sum = 0.0, e_sum = 0.0;
  while (static_cast<int>(res.laps.size()) < options.laps) {
    const sim::StepResult& step = stack.tick();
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
  return res;
}

std::string endurance_table(const EnduranceResult& r) {
  std::string out = " lap   time_s  expert_s  valid  interv  ebrake  speed_err_kph  max_jerk  events\n";
  char buf[256];
  for (const LapMetrics& m : r.laps) {
    std::string ev;
    for (const auto& e : m.record.events) {
      if (!ev.empty()) ev += ',';
      ev += sim::to_string(e.kind);
    }
    std::snprintf(buf, sizeof buf, "%4d  %7.2f  %8.2f  %5s  %6d  %6d  %13.2f  %8.2f  %s\n", m.record.index,
                  m.record.time_s(), m.expert_time_s, m.record.valid() ? "yes" : "NO", m.interventions,
                  m.emergency_brakes, m.speed_error_mps * 3.6, m.max_jerk_mps3, ev.empty() ? "-" : ev.c_str());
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
  nlohmann::json laps = nlohmann::json::array();
  for (const LapMetrics& m : r.laps) {
    laps.push_back({{"lap", m.record.index},
                    {"time_s", m.record.time_s()},
                    {"expert_time_s", m.expert_time_s},
                    {"valid", m.record.valid()},
                    {"interventions", m.interventions},
                    {"emergency_brakes", m.emergency_brakes},
                    {"speed_error_mps", std::isfinite(m.speed_error_mps) ? nlohmann::json(m.speed_error_mps) : nlohmann::json()},
                    {"max_jerk_mps3", m.max_jerk_mps3}});
  }
  j["lap_metrics"] = laps;
  return j.dump(2);
}

}  // namespace sp::app
