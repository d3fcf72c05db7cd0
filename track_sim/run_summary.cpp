#include "track_sim/run_summary.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

#include "common/units.h"

namespace sp::sim {

int RunSummary::laps_completed() const {
  return static_cast<int>(std::count_if(laps.begin(), laps.end(), [](const LapRecord& l) { return l.completed; }));
}

int RunSummary::laps_failed() const {
  return static_cast<int>(std::count_if(laps.begin(), laps.end(), [](const LapRecord& l) { return !l.valid(); }));
}

int RunSummary::count(LapEvent::Kind k) const {
  int n = 0;
  for (const LapRecord& l : laps) n += l.count(k);
  return n;
}

std::string format_lap_table(const RunSummary& run) {
  std::string out = " lap   time_s  max_kph  stops  valid  events\n";
  char buf[256];
  for (const LapRecord& l : run.laps) {
    std::map<std::string, int> counts;
    for (const LapEvent& e : l.events) ++counts[std::string(to_string(e.kind)) + (fails_lap(e.kind) ? "(" + e.detail + ")" : "")];
    std::string ev;
    for (const auto& [k, n] : counts) ev += (ev.empty() ? "" : ", ") + k + (n > 1 ? " x" + std::to_string(n) : "");
    std::snprintf(buf, sizeof buf, "%4d  %7.2f  %7.1f  %5d  %5s  %s\n", l.index, l.time_s(),
                  mps_to_kph(l.max_speed_mps), l.stops, l.valid() ? "yes" : "NO",
                  ev.empty() ? "-" : ev.c_str());
    out += buf;
  }
  return out;
}

std::string summary_json(const RunSummary& run, const std::string& track_name,
                         unsigned long long seed, const std::string& driver) {
  nlohmann::json j;
  j["track"] = track_name;
  j["seed"] = seed;
  j["driver"] = driver;
  j["laps_completed"] = run.laps_completed();
  j["laps_failed"] = run.laps_failed();
  j["collisions"] = run.count(LapEvent::Kind::Collision);
  j["off_track"] = run.count(LapEvent::Kind::OffTrack);
  j["barrier_violations"] = run.count(LapEvent::Kind::BarrierViolation);
  j["timeouts"] = run.count(LapEvent::Kind::Timeout);
  j["stop_distance_violations"] = run.count(LapEvent::Kind::StopDistanceViolation);
  j["interventions"] = run.count(LapEvent::Kind::Intervention);
  j["emergency_brakes"] = run.count(LapEvent::Kind::EmergencyBrake);
  j["takeovers"] = run.count(LapEvent::Kind::Takeover);
  nlohmann::json laps = nlohmann::json::array();
  for (const LapRecord& l : run.laps) {
    nlohmann::json e = nlohmann::json::array();
    for (const LapEvent& ev : l.events) e.push_back({{"t_s", ev.t_s}, {"kind", to_string(ev.kind)}, {"detail", ev.detail}});
    laps.push_back({{"lap", l.index}, {"time_s", l.time_s()}, {"max_speed_kph", mps_to_kph(l.max_speed_mps)},
                    {"stops", l.stops}, {"completed", l.completed}, {"valid", l.valid()}, {"events", e}});
  }
  j["laps"] = laps;
  return j.dump(2);
}

}  // namespace sp::sim
