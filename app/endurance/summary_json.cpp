// The endurance summary JSON (endurance.h): written from a result, read back exactly, one
// track's or a suite's. The figures at the top of a track's summary are summarize()'s; the
// lap_metrics hold what it computes them from, so a reader rebuilds the run.
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "app/endurance/endurance.h"
#include "nets/dataset/json_doc.h"

namespace sp::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

/// finite_or_null()'s inverse: the number at `ptr` in [lo, hi], or `when_null` where it is null.
double number_or(const data::JsonDoc& doc, const std::string& ptr, double lo, double hi, double when_null) {
  if (doc.has(ptr) && doc.root().at(nlohmann::json::json_pointer(ptr)).is_null()) return when_null;
  return doc.number(ptr, lo, hi);
}

EnduranceResult endurance_from_doc(const data::JsonDoc& doc, const std::string& at);

}  // namespace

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
  j["max_sustained_offset_m"] = r.max_sustained_offset_m;
  j["takeover_requests"] = r.takeover_requests();
  j["unexplained_stops"] = r.unexplained_stops();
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
    nlohmann::json unexplained = nlohmann::json::array();
    for (const UnexplainedStop& u : m.unexplained_stops)
      unexplained.push_back({{"t_s", u.t_s}, {"s_m", u.s_m}, {"expert_stop_age_s", finite_or_null(u.expert_stop_age_s)}});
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
                        {"unexplained_stops", unexplained},
                        {"standing_engaged_s", m.standing_engaged_s},
                        {"max_tracking_offset_m", m.max_tracking_offset_m},
                        {"max_sustained_offset_m", m.max_sustained_offset_m},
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
  for (const EnduranceResult& r : tracks) suite.push_back(nlohmann::json::parse(endurance_json(r)));
  const SuiteTotals t = suite_totals(tracks);
  nlohmann::json j;
  j["suite"] = suite;
  j["tracks"] = t.tracks;
  j["laps"] = t.laps;
  j["laps_failed"] = t.laps_failed;
  j["failed_laps_per_100"] = t.failed_per_100();
  j["collisions"] = t.collisions;
  j["off_track"] = t.off_track;
  j["barrier_violations"] = t.barrier_violations;
  j["timeouts"] = t.timeouts;
  j["emergency_brakes"] = t.emergency_brakes;
  j["takeover_requests"] = t.takeover_requests;
  j["takeovers"] = t.takeovers;
  j["unexplained_stops"] = t.unexplained_stops;
  j["engaged_fraction"] = t.engaged_fraction;
  return j.dump(2);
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
    const std::size_t nu = doc.array(p + "unexplained_stops", 1'000'000);
    for (std::size_t k = 0; k < nu; ++k) {
      const std::string q = p + "unexplained_stops/" + std::to_string(k) + "/";
      m.unexplained_stops.push_back({doc.number(q + "t_s", 0.0, kBig), doc.number(q + "s_m", -kBig, kBig),
                                     number_or(doc, q + "expert_stop_age_s", 0.0, kBig, kInf)});
    }
    m.standing_engaged_s = doc.number(p + "standing_engaged_s", 0.0, kBig);
    m.max_tracking_offset_m = doc.number(p + "max_tracking_offset_m", 0.0, kBig);
    m.max_sustained_offset_m = doc.number(p + "max_sustained_offset_m", 0.0, kBig);
    m.speed_error_mps = number_or(doc, p + "speed_error_mps", 0.0, kBig, kNaN);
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
