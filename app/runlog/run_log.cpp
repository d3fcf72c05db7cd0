#include "app/runlog/run_log.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sp::runlog {

using nlohmann::json;

namespace {

json num(double v) {
  if (std::isfinite(v)) return v;
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

double to_num(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::runtime_error("bad number '" + s + "'");
}

json cmd(const ActuatorCommand& c) { return json::array({num(c.accel_mps2), num(c.curvature_1pm)}); }
ActuatorCommand to_cmd(const json& j) { return {to_num(j.at(0)), to_num(j.at(1))}; }

/// A flat array of records of `stride` numbers, at most `max_records` of them.
std::vector<double> flat_numbers(const json& a, std::size_t stride, int max_records, const char* what) {
  if (!a.is_array() || a.size() % stride != 0 || a.size() / stride > static_cast<std::size_t>(max_records))
    throw std::runtime_error(std::string(what) + ": " + std::to_string(a.size()) + " numbers (records of " +
                             std::to_string(stride) + ", at most " + std::to_string(max_records) + ")");
  std::vector<double> v;
  v.reserve(a.size());
  for (const json& x : a) v.push_back(to_num(x));
  return v;
}

}  // namespace

std::string tick_to_line(const rt::TickInputs& in, const rt::TickOutputs& out) {
  const sup::SupervisorInput& s = in.supervisor;
  const VehicleState& v = s.vehicle;
  const sup::SupervisorDecision& d = out.decision;
  json j;
  j["tick"] = in.tick;
  j["t"] = num(s.t_s);
  j["dt"] = num(s.dt_s);
  j["veh"] = {num(v.pose.x_m), num(v.pose.y_m), num(v.pose.yaw_rad), num(v.speed_mps), num(v.accel_mps2),
              num(v.yaw_rate_rps), num(v.steer_angle_rad), num(v.curvature_1pm)};
  j["v2"] = num(s.second_speed_mps);
  j["nets"] = {num(s.nets.target_speed_mps), num(s.nets.speed_stamp_s), num(s.nets.curvature_1pm),
               num(s.nets.curvature_stamp_s)};
  j["frame"] = {s.frame.sequence, num(s.frame.stamp_s), s.frame.content_hash};
  j["obst"] = num(s.obstacle_distance_m);
  j["zone"] = num(s.zone_speed_cap_mps);
  j["path_k"] = num(s.path_curvature_1pm);
  j["path_d"] = num(s.path_curvature_distance_m);
  j["op"] = {s.op.engage, s.op.cancel, s.op.brake_pressed, s.op.gas_pressed, num(s.op.steer_torque_nm)};
  j["bus"] = {num(s.bus.vehicle_msg_age_s), num(s.bus.heartbeat_age_s), s.bus.counter_errors_total,
              s.bus.checksum_errors_total};
  j["map_k"] = num(in.supervisor.fallback_curvature_1pm);
  {
    const sup::LaneCorridor& c = s.corridor;
    json pts = json::array();
    for (int i = 0; i < std::clamp(c.count, 0, sup::kMaxCorridorPoints); ++i) {
      pts.push_back(num(c.centreline[static_cast<std::size_t>(i)].x_m));
      pts.push_back(num(c.centreline[static_cast<std::size_t>(i)].y_m));
    }
    j["corr"] = {c.valid, num(c.stamp_s), num(c.half_width_m), c.count, pts};
    const sup::PerceivedObstacles& o = s.obstacles;
    json items = json::array();
    for (int i = 0; i < std::clamp(o.count, 0, sup::kMaxObstacles); ++i) {
      const sup::ObstacleReport& r = o.items[static_cast<std::size_t>(i)];
      items.push_back(num(r.x_m));
      items.push_back(num(r.y_m));
      items.push_back(num(r.radius_m));
    }
    j["objs"] = {o.valid, num(o.stamp_s), o.count, items};
  }
  j["state"] = std::string(sup::state_name(d.state));
  j["target"] = {num(d.target_speed_mps), num(d.target_curvature_1pm)};
  j["lat_src"] = sup::lateral_source_name(d.lateral_source);
  j["cap"] = {num(d.caps.effective_mps), std::string(sup::cap_source_name(d.caps.binding))};
  j["accel_iv"] = {num(d.accel.min_mps2), num(d.accel.max_mps2)};
  j["forced"] = d.forced_accel_mps2 ? num(*d.forced_accel_mps2) : json();
  j["faults"] = d.faults.names();
  json ev = json::array();
  for (const sup::Event& e : d.events) ev.push_back({num(e.t_s), std::string(sup::event_kind_name(e.kind)), e.detail});
  j["events"] = ev;
  j["proposed"] = cmd(out.proposed);
  j["gated"] = cmd(out.gated);
  j["enabled"] = {out.accel_enabled, out.steer_enabled};
  return j.dump();
}

LoggedTick tick_from_line(const std::string& line, const std::string& source, int line_no) {
  LoggedTick t;
  t.line = line_no;
  try {
    const json j = json::parse(line);
    sup::SupervisorInput& s = t.inputs.supervisor;
    VehicleState& v = s.vehicle;
    t.inputs.tick = j.at("tick").get<std::uint64_t>();
    s.t_s = to_num(j.at("t"));
    s.dt_s = to_num(j.at("dt"));
    const json& veh = j.at("veh");
    v.pose.x_m = to_num(veh.at(0));
    v.pose.y_m = to_num(veh.at(1));
    v.pose.yaw_rad = to_num(veh.at(2));
    v.speed_mps = to_num(veh.at(3));
    v.accel_mps2 = to_num(veh.at(4));
    v.yaw_rate_rps = to_num(veh.at(5));
    v.steer_angle_rad = to_num(veh.at(6));
    v.curvature_1pm = to_num(veh.at(7));
    s.second_speed_mps = to_num(j.at("v2"));
    const json& n = j.at("nets");
    s.nets = {to_num(n.at(0)), to_num(n.at(1)), to_num(n.at(2)), to_num(n.at(3))};
    const json& f = j.at("frame");
    s.frame = {f.at(0).get<std::uint64_t>(), to_num(f.at(1)), f.at(2).get<std::uint64_t>()};
    s.obstacle_distance_m = to_num(j.at("obst"));
    s.zone_speed_cap_mps = to_num(j.at("zone"));
    s.path_curvature_1pm = to_num(j.at("path_k"));
    s.path_curvature_distance_m = j.contains("path_d") ? to_num(j.at("path_d")) : 0.0;  // older logs: 0
    const json& op = j.at("op");
    s.op = {op.at(0).get<bool>(), op.at(1).get<bool>(), op.at(2).get<bool>(), op.at(3).get<bool>(), to_num(op.at(4))};
    const json& bus = j.at("bus");
    s.bus = {to_num(bus.at(0)), to_num(bus.at(1)), bus.at(2).get<std::uint64_t>(), bus.at(3).get<std::uint64_t>()};
    s.fallback_curvature_1pm = to_num(j.at("map_k"));
    {
      const json& c = j.at("corr");
      s.corridor.valid = c.at(0).get<bool>();
      s.corridor.stamp_s = to_num(c.at(1));
      s.corridor.half_width_m = to_num(c.at(2));
      s.corridor.count = c.at(3).get<int>();
      const std::vector<double> pts = flat_numbers(c.at(4), 2, sup::kMaxCorridorPoints, "corr");
      for (std::size_t i = 0; i < pts.size() / 2; ++i) s.corridor.centreline[i] = {pts[2 * i], pts[2 * i + 1]};
      const json& o = j.at("objs");
      s.obstacles.valid = o.at(0).get<bool>();
      s.obstacles.stamp_s = to_num(o.at(1));
      s.obstacles.count = o.at(2).get<int>();
      const std::vector<double> items = flat_numbers(o.at(3), 3, sup::kMaxObstacles, "objs");
      for (std::size_t i = 0; i < items.size() / 3; ++i)
        s.obstacles.items[i] = {items[3 * i], items[3 * i + 1], items[3 * i + 2]};
    }
    // Outputs as logged: the fields replay compares (see replay.h).
    sup::SupervisorDecision& d = t.outputs.decision;
    d.t_s = s.t_s;
    const std::string state = j.at("state").get<std::string>();
    bool known = false;
    for (sup::State st : sup::kAllStates) {
      if (sup::state_name(st) == state) {
        d.state = st;
        known = true;
      }
    }
    if (!known) throw std::runtime_error("unknown state '" + state + "'");
    d.target_speed_mps = to_num(j.at("target").at(0));
    d.target_curvature_1pm = to_num(j.at("target").at(1));
    const std::string src = j.at("lat_src").get<std::string>();
    if (src == sup::lateral_source_name(sup::LateralSource::kFallback)) d.lateral_source = sup::LateralSource::kFallback;
    else if (src != sup::lateral_source_name(sup::LateralSource::kNetwork))
      throw std::runtime_error("unknown lateral source '" + src + "'");
    d.caps.effective_mps = to_num(j.at("cap").at(0));
    d.accel = {to_num(j.at("accel_iv").at(0)), to_num(j.at("accel_iv").at(1))};
    if (!j.at("forced").is_null()) d.forced_accel_mps2 = to_num(j.at("forced"));
    for (const json& e : j.at("events")) {
      sup::Event ev;
      ev.t_s = to_num(e.at(0));
      const std::string kind = e.at(1).get<std::string>();
      for (int k = 0; k <= static_cast<int>(sup::EventKind::kLast); ++k)
        if (sup::event_kind_name(static_cast<sup::EventKind>(k)) == kind) ev.kind = static_cast<sup::EventKind>(k);
      ev.detail = e.at(2).get<std::string>();
      d.events.push_back(ev);
    }
    t.outputs.proposed = to_cmd(j.at("proposed"));
    t.outputs.gated = to_cmd(j.at("gated"));
    t.outputs.accel_enabled = j.at("enabled").at(0).get<bool>();
    t.outputs.steer_enabled = j.at("enabled").at(1).get<bool>();
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ":" + std::to_string(line_no) + ": " + e.what());
  }
  return t;
}

RunLogWriter::RunLogWriter(const std::string& path, const RunLogHeader& header) : out_(path), path_(path) {
  if (!out_) throw std::runtime_error("cannot write run log " + path);
  json h{{"runlog", header.version}, {"controller_file", header.controller_file}, {"track", header.track},
         {"seed", header.seed}, {"policy", header.policy}};
  out_ << h.dump() << "\n";
}

void RunLogWriter::write(const rt::TickRecord& r) { write(*r.inputs, *r.outputs); }

void RunLogWriter::write(const rt::TickInputs& in, const rt::TickOutputs& out) {
  out_ << tick_to_line(in, out) << "\n";
  ++ticks_;
}

RunLog read_run_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open run log");
  RunLog log;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    if (n == 1) {
      try {
        const json h = json::parse(line);
        log.header.version = h.at("runlog").get<int>();
        log.header.controller_file = h.value("controller_file", log.header.controller_file);
        log.header.track = h.value("track", "");
        log.header.seed = h.value("seed", 0ull);
        log.header.policy = h.value("policy", "");
      } catch (const std::exception& e) {
        throw std::runtime_error(path + ":1: not a run log header: " + e.what());
      }
      if (log.header.version != kRunLogVersion)
        throw std::runtime_error(path + ":1: run log version " + std::to_string(log.header.version) +
                                 " (this build reads version " + std::to_string(kRunLogVersion) + ")");
      continue;
    }
    log.ticks.push_back(tick_from_line(line, path, n));
  }
  if (n == 0) throw std::runtime_error(path + ": empty run log");
  return log;
}

}  // namespace sp::runlog
