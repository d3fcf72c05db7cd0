#include "app/recording/recorder.h"
#include "common/fnv1a.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "nets/dataset/stop_segmenter.h"
#include "common/units.h"
#include "nets/dataset/dataset_writer.h"
#include "track_sim/camera_renderer.h"
#include "track_sim/expert_driver.h"
#include "track_sim/rng.h"
#include "track_sim/sim_session.h"

namespace sp::rec {
namespace {

/// A frame waiting for its label (the speed 0.5 s later), with the sequence cut it opens.
struct Pending {
  cv::Mat img;
  data::FrameLabel label;
  bool opens_sequence = false;
  data::SequenceInfo info;           ///< of the sequence it opens
  bool prev_ends_with_stop = false;  ///< how the sequence before it ends
  std::string prev_stop_cause;
};

std::string scenario_id(const sim::LapPlan& plan) {
  int b = 0, t = 0, l = 0;
  for (const auto& p : plan.barriers) b += p.close ? 1 : 0;
  for (const auto& p : plan.triangles) t += p.present ? 1 : 0;
  for (const auto& p : plan.leads) l += p.present ? 1 : 0;
  char buf[48];
  std::snprintf(buf, sizeof buf, "B%dT%dL%d", b % 1000, t % 1000, l % 1000);
  return buf;
}

}  // namespace

std::string RecordOptions::validate() const {
  if (laps < 1) return "--laps must be >= 1";
  if (styles.empty()) return "--styles must name at least one style";
  for (const auto& s : styles) sim::driver_style(s);  // throws with the known names
  if (!(lateral_aug_per_s >= 0.0 && lateral_aug_per_s <= camera_rate_hz)) return "lateral_aug_per_s must be in [0, camera rate]";
  if (!(camera_rate_hz > 0.0 && camera_rate_hz <= 100.0)) return "camera_rate_hz must be in (0, 100]";
  if (!(label_horizon_s * camera_rate_hz >= 1.0)) return "label_horizon_s must be at least one camera frame";
  return {};
}

std::vector<std::string> track_files(const std::vector<std::string>& args, std::size_t max_tracks) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  auto add = [&](const std::string& f) {
    if (out.size() >= max_tracks)
      throw std::invalid_argument("--track: more than " + std::to_string(max_tracks) + " tracks");
    out.push_back(f);
  };
  auto is_track = [](const fs::path& p) { return p.extension() == ".yaml" || p.extension() == ".yml"; };
  for (const auto& a : args) {
    const fs::path p(a);
    if (fs::is_directory(p)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file() && is_track(e.path())) in_dir.push_back(e.path().string());
      if (in_dir.empty()) throw std::invalid_argument("--track " + a + ": folder holds no *.yaml / *.yml track");
      std::sort(in_dir.begin(), in_dir.end());
      for (const auto& f : in_dir) add(f);
    } else if (p.extension() == ".txt" || p.extension() == ".list") {
      std::ifstream in(p);
      if (!in) throw std::invalid_argument("--track " + a + ": cannot read the list");
      std::size_t n = 0;
      int line_no = 0;
      for (std::string line; std::getline(in, line);) {
        ++line_no;
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
        const auto first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        const fs::path t = fs::path(line.substr(first)).is_absolute() ? fs::path(line.substr(first))
                                                                        : p.parent_path() / line.substr(first);
        if (!fs::is_regular_file(t))
          throw std::invalid_argument(a + ":" + std::to_string(line_no) + ": track: no such file " + t.string());
        add(t.string());
        ++n;
      }
      if (n == 0) throw std::invalid_argument("--track " + a + ": the list names no track");
    } else {
      if (!fs::is_regular_file(p)) throw std::invalid_argument("--track " + a + ": no such file or folder");
      add(a);
    }
  }
  return out;
}

std::string track_dataset_dir(const std::string& out_root, std::size_t index, const std::string& track_name) {
  std::string name = track_name;
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  char prefix[16];
  std::snprintf(prefix, sizeof prefix, "%03zu_", index % 1000);
  return (std::filesystem::path(out_root) / (prefix + name)).string();
}

double lateral_correction_curvature(const sim::Track& track, const Pose2& pose, double s_m, double speed_mps) {
  const double look = std::clamp(2.5 + 0.35 * speed_mps, 3.0, 8.0);
  const Eigen::Vector2d target = track.lane_point(s_m + look);
  const double dx = target.x() - pose.x_m, dy = target.y() - pose.y_m;
  const double lx = std::cos(pose.yaw_rad) * dx + std::sin(pose.yaw_rad) * dy;
  const double ly = -std::sin(pose.yaw_rad) * dx + std::cos(pose.yaw_rad) * dy;
  return 2.0 * ly / std::max(lx * lx + ly * ly, 1e-6);
}

std::string dataset_id(const std::string& track_name, const RecordOptions& o) {
  Fnv1a fnv;
  auto add = [&](const std::string& s) { fnv.add(s); };
  for (const auto& s : o.styles) add(s + ",");
  add(o.randomize_appearance ? "A1" : "A0");
  add(o.lateral_aug ? "L1" : "L0");
  add(std::to_string(o.lateral_aug_per_s) + std::to_string(o.camera_rate_hz) + std::to_string(o.label_horizon_s));
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(fnv.value() & 0xffffffffu));
  return "sim-" + track_name + "-seed" + std::to_string(o.seed) + "-laps" + std::to_string(o.laps) + "-" + hex;
}

RecordSummary record_dataset(const sim::Track& track, const std::string& out_dir, const RecordOptions& o) {
  if (const std::string e = o.validate(); !e.empty()) throw std::invalid_argument(e);
  sim::SimConfig cfg;
  cfg.seed = o.seed;
  sim::SimSession session(track, cfg);
  const double dt = cfg.physics_dt_s;
  const auto every = static_cast<std::uint64_t>(std::lround(1.0 / (o.camera_rate_hz * dt)));
  const std::size_t horizon = static_cast<std::size_t>(std::lround(o.label_horizon_s * o.camera_rate_hz));
  const auto lateral_every = o.lateral_aug && o.lateral_aug_per_s > 0
                                 ? static_cast<std::uint64_t>(std::lround(o.camera_rate_hz / o.lateral_aug_per_s))
                                 : 0;

  data::DatasetMeta meta;
  meta.id = dataset_id(track.name(), o);
  meta.source = "sim";
  meta.track = track.name();
  meta.seed = o.seed;
  meta.camera.rate_hz = o.camera_rate_hz;
  data::DatasetWriter writer(out_dir, meta);
  sim::CameraRenderer camera(track);

  RecordSummary sum;
  sum.id = meta.id;
  std::deque<Pending> pending;
  std::vector<std::pair<cv::Mat, data::FrameLabel>> lateral;
  data::SequenceInfo lateral_info;

  auto flush_lateral = [&] {
    if (lateral.empty()) return;
    writer.begin_sequence(lateral_info);
    for (auto& [img, l] : lateral) writer.add_frame(img, l);
    writer.end_sequence(false, "");
    sum.lateral_frames += lateral.size();
    lateral.clear();
  };
  auto write_front = [&](double label_speed) {
    Pending& p = pending.front();
    p.label.label_speed_mps = label_speed;
    if (p.opens_sequence) {
      if (writer.sequence_open()) {
        writer.end_sequence(p.prev_ends_with_stop, p.prev_stop_cause);
        if (p.prev_ends_with_stop) ++sum.stops_by_cause[p.prev_stop_cause.empty() ? "other" : p.prev_stop_cause];
        flush_lateral();
      }
      writer.begin_sequence(p.info);
    }
    writer.add_frame(p.img, p.label);
    pending.pop_front();
  };

  int lap = 1;
  std::size_t style_i = 0;
  auto expert = std::make_unique<sim::ExpertDriver>(track, sim::driver_style(o.styles[0]));
  auto lap_info = [&](bool restart) {
    data::SequenceInfo info;
    info.lap = lap;
    info.seed = sim::mix_seed(o.seed, static_cast<std::uint64_t>(lap));
    info.style = expert->style().name;
    info.appearance_json = camera.appearance().to_json();
    info.is_restart = restart;
    return info;
  };
  auto set_lap_appearance = [&] {
    const std::uint64_t s = sim::mix_seed(o.seed, static_cast<std::uint64_t>(lap));
    camera.set_appearance(o.randomize_appearance ? sim::Appearance::draw(s) : sim::Appearance::neutral(s));
    lateral_info = lap_info(false);
    lateral_info.kind = "lateral_aug";
  };
  set_lap_appearance();
  data::StopSegmenter seg;
  bool open_next = true, next_restart = false, prev_stop = false;
  std::string rest_cause, prev_cause;
  sim::Rng lat_rng(sim::mix_seed(o.seed, 0x1A7));
  std::uint64_t frame_no = 0;

  while (lap <= o.laps) {
    if (o.should_stop && o.should_stop()) {
      sum.interrupted = true;
      break;
    }
    const sim::GroundTruth gt = session.ground_truth();
    const ActuatorCommand cmd = expert->drive(gt, dt);
    const sim::StepResult r = session.step(cmd);
    if (r.lap_finished) {
      ++sum.laps;
      if (r.lap_finished->valid()) ++sum.laps_valid;
      if (o.on_progress) o.on_progress({sum.laps, o.laps, writer.frames_written(), session.clock().now_s()});
      if (++lap > o.laps) break;
      expert = std::make_unique<sim::ExpertDriver>(track, sim::driver_style(o.styles[++style_i % o.styles.size()]));
      set_lap_appearance();
      open_next = true;
      next_restart = seg.at_rest();
      prev_stop = false;
      prev_cause.clear();
    }
    if (session.step_count() % every != 0) continue;
    const sim::GroundTruth now = session.ground_truth();
    const double v = now.ego.speed_mps;
    switch (seg.update(v)) {
      case data::StopSegmenter::Event::CameToRest: rest_cause = expert->stop_cause(); break;
      case data::StopSegmenter::Event::Departed:
        open_next = true;
        next_restart = true;
        prev_stop = true;
        prev_cause = rest_cause;
        break;
      case data::StopSegmenter::Event::None: break;
    }
    // Frames 0.5 s old now know their label.
    while (!pending.empty() && pending.size() >= horizon) write_front(v);
    Pending p;
    p.img = camera.render(session.world(), frame_no++);
    data::FrameLabel& l = p.label;
    l.t_s = now.t_s;
    l.speed_mps = v;
    l.accel_mps2 = now.ego.accel_mps2;
    l.target_speed_mps = expert->target_speed_mps();
    l.curvature_1pm = cmd.curvature_1pm;
    l.steer_rad = now.ego.steer_angle_rad;
    l.s_m = now.ego_s_m;
    l.lateral_m = now.lateral_m;
    l.heading_err_rad = now.heading_error_rad;
    l.stop_cause = expert->stop_cause();
    l.stop_dist_m = l.stop_cause.empty() ? std::numeric_limits<double>::infinity() : std::max(0.0, expert->stop_distance_m());
    l.barrier_state = session.world().barrier_count() > 0 ? sim::to_string(session.scenario().barrier_state(0)) : "";
    l.lap = lap;
    l.scenario_id = scenario_id(session.scenario().plan());
    if (open_next) {
      p.opens_sequence = true;
      p.info = lap_info(next_restart);
      p.prev_ends_with_stop = prev_stop;
      p.prev_stop_cause = prev_cause;
      open_next = false;
    }
    if (lateral_every > 0 && frame_no % lateral_every == 0 && v > 1.0) {
      const double shift = (lat_rng.bernoulli(0.5) ? 1 : -1) * lat_rng.uniform(0.5, 1.0);
      const double yaw = (lat_rng.bernoulli(0.5) ? 1 : -1) * lat_rng.uniform(deg_to_rad(3.0), deg_to_rad(6.0));
      Pose2 pose = now.ego.pose;
      pose.x_m += -std::sin(pose.yaw_rad) * shift;
      pose.y_m += std::cos(pose.yaw_rad) * shift;
      pose.yaw_rad += yaw;
      data::FrameLabel ll = l;
      ll.label_speed_mps = v;
      ll.shift_m = shift;
      ll.yaw_offset_rad = yaw;
      ll.lateral_m = l.lateral_m + shift;
      ll.heading_err_rad = l.heading_err_rad + yaw;
      ll.curvature_1pm = lateral_correction_curvature(track, pose, now.ego_s_m, v);
      lateral.emplace_back(camera.render(pose, sim::capture_scene(session.world(), track), frame_no + (1ull << 40)), ll);
    }
    pending.push_back(std::move(p));
  }
  const double last_v = session.ground_truth().ego.speed_mps;
  while (!pending.empty()) write_front(last_v);
  if (writer.sequence_open()) writer.end_sequence(seg.at_rest(), seg.at_rest() ? expert->stop_cause() : "");
  if (seg.at_rest() && !expert->stop_cause().empty()) ++sum.stops_by_cause[expert->stop_cause()];
  flush_lateral();
  sum.sequences = writer.sequences().size();
  sum.frames = writer.frames_written();
  sum.sim_time_s = session.clock().now_s();
  return sum;
}

}  // namespace sp::rec
