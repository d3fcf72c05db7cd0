#include "app/endurance/endurance.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "nets/dataset/json_doc.h"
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
  run.loop().set_observer([&](const rt::TickRecord& r) {
    const auto& d = r.outputs->decision;
    const VehicleState& v = r.inputs->supervisor.vehicle;
    comfort.add(v.accel_mps2, d.longitudinal_active && !d.forced_accel_mps2);
    prof.add(run.session().world().ego_s_m(), v.speed_mps);
    ++m.ticks;
    if (d.active) ++m.engaged_ticks;
    standing_s = (d.engaged && v.speed_mps < 0.1) ? standing_s + r.inputs->supervisor.dt_s : 0.0;
    m.standing_engaged_s = std::max(m.standing_engaged_s, standing_s);
    m.max_tracking_offset_m = std::max(m.max_tracking_offset_m, std::abs(d.tracking_offset_m));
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

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

EnduranceResult endurance_from_doc(const data::JsonDoc& doc, const std::string& at);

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

rt::OperatorConfig endurance_operator() {
  rt::OperatorConfig op;
  op.expert_longitudinal = true;  // the safety driver drives when the system does not
  op.engage_at_s = 1.0;
  op.auto_engage_after_s = 3.0;
  op.takeover_after_s = 1.0;
  return op;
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
  r.max_standing_engaged_s = r.max_tracking_offset_m = 0.0;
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

std::string endurance_json(const EnduranceResult& r) {
  nlohmann::json j = nlohmann::json::parse(sim::summary_json(r.run, r.track, r.seed, r.policy));
  using K = sim::LapEvent::Kind;
  j["laps_total"] = r.laps_total;
  if (!r.shard.whole()) j["shard"] = std::to_string(r.shard.index) + "/" + std::to_string(r.shard.count);
  j["over_can"] = r.over_can;
  j["interventions"] = r.run.count(K::Intervention);
  j["emergency_brakes"] = r.run.count(K::EmergencyBrake);
  j["takeovers"] = r.run.count(K::Takeover);
  j["stop_distance_violations"] = r.run.count(K::StopDistanceViolation);
  j["accel_min_mps2"] = r.accel_min_mps2;
  j["accel_max_mps2"] = r.accel_max_mps2;
  j["jerk_p99_mps3"] = r.jerk_p99_mps3;
  j["jerk_filter"] = "butterworth2 2 Hz on measured accel, backward difference";
  j["lap_time_ratio_vs_expert"] = finite_or_null(r.lap_time_ratio);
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
    nlohmann::json events = nlohmann::json::array();
    for (const sim::LapEvent& e : m.record.events)
      events.push_back({{"t_s", e.t_s}, {"kind", sim::to_string(e.kind)}, {"detail", e.detail}});
    nlohmann::json jerk = nlohmann::json::array();
    for (const auto& [bin, n] : m.jerk.bins()) jerk.push_back({bin, n});
    nlohmann::json l = {{"lap", m.record.index},
                        {"time_s", m.record.time_s()},
                        {"start_t_s", m.record.start_t_s},
                        {"end_t_s", m.record.end_t_s},
                        {"max_speed_mps", m.record.max_speed_mps},
                        {"stops", m.record.stops},
                        {"completed", m.record.completed},
                        {"events", events},
                        {"expert_time_s", m.expert_time_s},
                        {"valid", m.record.valid()},
                        {"interventions", m.interventions},
                        {"emergency_brakes", m.emergency_brakes},
                        {"takeover_requests", m.takeover_requests},
                        {"takeovers", m.takeovers},
                        {"standing_engaged_s", m.standing_engaged_s},
                        {"max_tracking_offset_m", m.max_tracking_offset_m},
                        {"speed_error_mps", finite_or_null(m.speed_error_mps)},
                        {"max_jerk_mps3", m.max_jerk_mps3},
                        {"ticks", m.ticks},
                        {"engaged_ticks", m.engaged_ticks},
                        {"accel_min_mps2", m.accel_min_mps2},
                        {"accel_max_mps2", m.accel_max_mps2},
                        {"jerk_bin_mps3", JerkHistogram::kBin_mps3},
                        {"jerk_histogram", jerk}};
    if (m.can)
      l["can"] = {{"frames", m.can->frames},
                  {"counter_errors", m.can->counter_errors},
                  {"checksum_errors", m.can->checksum_errors},
                  {"timeouts", m.can->timeouts}};
    laps.push_back(std::move(l));
  }
  j["lap_metrics"] = laps;
  return j.dump(2);
}

namespace {

std::vector<EnduranceResult> summaries_from_doc(const data::JsonDoc& doc) {
  if (!doc.has("/suite")) return {endurance_from_doc(doc, "")};
  std::vector<EnduranceResult> out;
  const std::size_t n = doc.array("/suite", 100'000);
  if (n == 0) doc.fail("/suite", "no track");
  for (std::size_t i = 0; i < n; ++i) out.push_back(endurance_from_doc(doc, "/suite/" + std::to_string(i)));
  return out;
}

}  // namespace

std::vector<EnduranceResult> read_endurance_json(const std::string& path) {
  constexpr std::size_t kMaxBytes = 256u << 20;
  return summaries_from_doc(data::JsonDoc::load(path, kMaxBytes, 18));
}

std::vector<EnduranceResult> parse_endurance_json(const std::string& text, const std::string& source) {
  return summaries_from_doc(data::JsonDoc::parse(source, text, 18));
}

std::string suite_json(const std::vector<EnduranceResult>& tracks) {
  if (tracks.size() == 1) return endurance_json(tracks.front());
  nlohmann::json suite = nlohmann::json::array();
  int laps = 0, failed = 0, requests = 0;
  std::uint64_t ticks = 0, engaged = 0;
  using K = sim::LapEvent::Kind;
  std::map<std::string, int> events;
  for (const EnduranceResult& r : tracks) {
    suite.push_back(nlohmann::json::parse(endurance_json(r)));
    laps += static_cast<int>(r.laps.size());
    failed += r.run.laps_failed();
    requests += r.takeover_requests();
    for (const LapMetrics& m : r.laps) ticks += m.ticks, engaged += m.engaged_ticks;
    for (K k : {K::Collision, K::OffTrack, K::BarrierViolation, K::Timeout, K::EmergencyBrake, K::Takeover})
      events[sim::to_string(k)] += r.run.count(k);
  }
  nlohmann::json j;
  j["suite"] = suite;
  j["tracks"] = tracks.size();
  j["laps"] = laps;
  j["laps_failed"] = failed;
  j["failed_laps_per_100"] = laps > 0 ? 100.0 * failed / laps : 0.0;
  j["collisions"] = events["collision"];
  j["off_track"] = events["off_track"];
  j["barrier_violations"] = events["barrier_violation"];
  j["timeouts"] = events["timeout"];
  j["emergency_brakes"] = events["emergency_brake"];
  j["takeover_requests"] = requests;
  j["takeovers"] = events["takeover"];
  j["engaged_fraction"] = ticks > 0 ? static_cast<double>(engaged) / static_cast<double>(ticks) : 0.0;
  return j.dump(2);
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

namespace {

EnduranceResult endurance_from_doc(const data::JsonDoc& doc, const std::string& at) {
  constexpr std::int64_t kMaxLaps = 1'000'000;
  constexpr double kBig = 1e12;
  EnduranceResult r;
  r.track = doc.string(at + "/track", 4096);
  r.seed = doc.uinteger(at + "/seed");
  r.policy = doc.string(at + "/driver", 4096);
  r.laps_total = static_cast<int>(doc.integer(at + "/laps_total", 1, kMaxLaps));
  r.over_can = doc.boolean(at + "/over_can");
  if (doc.has(at + "/shard")) {
    try {
      r.shard = EnduranceShard::parse(doc.string(at + "/shard", 64));
    } catch (const std::invalid_argument& e) {
      doc.fail(at + "/shard", e.what());
    }
  }
  const std::size_t n = doc.array(at + "/lap_metrics", static_cast<std::size_t>(kMaxLaps));
  std::map<int, std::size_t> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string p = at + "/lap_metrics/" + std::to_string(i) + "/";
    LapMetrics m;
    m.record.index = static_cast<int>(doc.integer(p + "lap", 1, r.laps_total));
    if (const auto [it, fresh] = seen.emplace(m.record.index, i); !fresh)
      doc.fail(p + "lap", "lap " + std::to_string(m.record.index) + " again (lap_metrics[" + std::to_string(it->second) + "])");
    if (!r.shard.has(m.record.index)) doc.fail(p + "lap", "not a lap of shard " + doc.string(at + "/shard", 64));
    m.record.start_t_s = doc.number(p + "start_t_s", 0.0, kBig);
    m.record.end_t_s = doc.number(p + "end_t_s", m.record.start_t_s, kBig);
    m.record.max_speed_mps = doc.number(p + "max_speed_mps", 0.0, kBig);
    m.record.stops = static_cast<int>(doc.integer(p + "stops", 0, kMaxLaps * 1000));
    m.record.completed = doc.boolean(p + "completed");
    const std::size_t ne = doc.array(p + "events", 1'000'000);
    for (std::size_t k = 0; k < ne; ++k) {
      const std::string q = p + "events/" + std::to_string(k) + "/";
      sim::LapEvent e;
      e.t_s = doc.number(q + "t_s", 0.0, kBig);
      const std::string kind = doc.string(q + "kind", 64);
      const auto parsed = sim::lap_event_kind(kind);
      if (!parsed) doc.fail(q + "kind", "unknown event kind '" + kind + "'");
      e.kind = *parsed;
      e.detail = doc.string(q + "detail", 4096);
      m.record.events.push_back(std::move(e));
    }
    m.expert_time_s = doc.number(p + "expert_time_s", 0.0, kBig);
    m.interventions = static_cast<int>(doc.integer(p + "interventions", 0, 1'000'000));
    m.emergency_brakes = static_cast<int>(doc.integer(p + "emergency_brakes", 0, 1'000'000));
    m.takeover_requests = static_cast<int>(doc.integer(p + "takeover_requests", 0, 1'000'000));
    m.takeovers = static_cast<int>(doc.integer(p + "takeovers", 0, 1'000'000));
    m.standing_engaged_s = doc.number(p + "standing_engaged_s", 0.0, kBig);
    m.max_tracking_offset_m = doc.number(p + "max_tracking_offset_m", 0.0, kBig);
    const bool no_error = doc.has(p + "speed_error_mps") &&
                          doc.root().at(nlohmann::json::json_pointer(p + "speed_error_mps")).is_null();
    m.speed_error_mps = no_error ? kNaN
                            : doc.number(p + "speed_error_mps", 0.0, kBig);
    m.max_jerk_mps3 = doc.number(p + "max_jerk_mps3", 0.0, kBig);
    m.ticks = doc.uinteger(p + "ticks");
    m.engaged_ticks = doc.uinteger(p + "engaged_ticks");
    if (m.engaged_ticks > m.ticks) doc.fail(p + "engaged_ticks", "more than ticks");
    m.accel_min_mps2 = doc.number(p + "accel_min_mps2", -kBig, kBig);
    m.accel_max_mps2 = doc.number(p + "accel_max_mps2", m.accel_min_mps2, kBig);
    if (doc.number(p + "jerk_bin_mps3", 0.0, kBig) != JerkHistogram::kBin_mps3)
      doc.fail(p + "jerk_bin_mps3", "not this build's bin of " + std::to_string(JerkHistogram::kBin_mps3) + " m/s^3");
    const std::size_t nb = doc.array(p + "jerk_histogram", 10'000'000);
    for (std::size_t k = 0; k < nb; ++k) {
      const std::string q = p + "jerk_histogram/" + std::to_string(k);
      if (doc.array(q, 2) != 2) doc.fail(q, "expected [bin, count]");
      m.jerk.add_count(doc.integer(q + "/0", 0, std::int64_t{1} << 40), doc.uinteger(q + "/1"));
    }
    if (doc.has(p + "can")) {
      CanLinkFigures c;
      c.frames = doc.uinteger(p + "can/frames");
      c.counter_errors = doc.uinteger(p + "can/counter_errors");
      c.checksum_errors = doc.uinteger(p + "can/checksum_errors");
      c.timeouts = doc.uinteger(p + "can/timeouts");
      m.can = c;
    }
    r.laps.push_back(std::move(m));
  }
  summarize(r);
  return r;
}

}  // namespace

}  // namespace sp::app
