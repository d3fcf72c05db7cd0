#include "app/recording/recorder.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "common/fnv1a.h"
#include "common/units.h"
#include "nets/dataset/dataset_writer.h"
#include "nets/dataset/stop_segmenter.h"
#include "runtime/sim/operator.h"
#include "runtime/sim/sim_run.h"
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
  if (policy != "expert" && policy != "net") return "--policy must be expert or net, not '" + policy + "'";
  if (policy == "net" && lateral_aug)
    return "--policy net records the states the networks reach: lateral augmentation is for the expert's data "
           "(add --no-lateral-aug)";
  if (policy == "net" && !randomize_appearance)
    return "--policy net: the run's camera draws its appearance per lap (--no-appearance-random is for the expert)";
  const double run_rate_hz = 1.0 / (rt::SimCarConfig{}.camera_period_steps * sim::SimConfig{}.physics_dt_s);
  if (policy == "net" && std::abs(camera_rate_hz - run_rate_hz) > 1e-9)
    return "--policy net records at the run's camera rate (" + std::to_string(std::lround(run_rate_hz)) + " Hz)";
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
  if (o.policy == "net") add("net:" + o.speed_model + "," + o.lateral_model);  // expert ids stay what they were
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(fnv.value() & 0xffffffffu));
  return std::string(o.policy == "net" ? "sim-dagger-" : "sim-") + track_name + "-seed" + std::to_string(o.seed) + "-laps" + std::to_string(o.laps) + "-" + hex;
}

namespace {

/// Frames -> sequences -> the writer, for both drivers. A sequence ends where the car comes to
/// rest and the next opens where it departs (StopSegmenter), and at each lap; the expert's frames
/// wait label_horizon frames for their label (the speed measured then), the on-policy ones come
/// labelled. Lateral-augmentation frames are written as one sequence after each drive sequence.
class SequenceStream {
 public:
  SequenceStream(data::DatasetWriter& writer, std::size_t horizon, RecordSummary& sum)
      : writer_(writer), horizon_(horizon), sum_(sum) {}

  /// A lap begins: the next frame opens a sequence of `info` (is_restart when the car stands).
  void begin_lap(const data::SequenceInfo& info, const data::SequenceInfo& lateral_info, bool restart) {
    lap_info_ = info;
    lateral_info_ = lateral_info;
    open_next_ = true;
    next_restart_ = restart;
    prev_stop_ = false;
    prev_cause_.clear();
  }
  /// The camera frame of this instant; `stop_cause` is what holds the driver now. `labelled`:
  /// l.label_speed_mps is set (on-policy); otherwise it becomes the speed horizon frames later.
  void frame(cv::Mat img, const data::FrameLabel& l, const std::string& stop_cause, bool labelled) {
    switch (seg_.update(l.speed_mps)) {
      case data::StopSegmenter::Event::CameToRest: rest_cause_ = stop_cause; break;
      case data::StopSegmenter::Event::Departed:
        open_next_ = true;
        next_restart_ = true;
        prev_stop_ = true;
        prev_cause_ = rest_cause_;
        break;
      case data::StopSegmenter::Event::None: break;
    }
    // Frames horizon frames old now know their label.
    while (!pending_.empty() && pending_.size() >= horizon_) write_front(l.speed_mps);
    Pending p;
    p.img = std::move(img);
    p.label = l;
    if (open_next_) {
      p.opens_sequence = true;
      p.info = lap_info_;
      p.info.is_restart = next_restart_;
      p.prev_ends_with_stop = prev_stop_;
      p.prev_stop_cause = prev_cause_;
      open_next_ = false;
    }
    pending_.push_back(std::move(p));
    if (labelled) write_front(pending_.front().label.label_speed_mps);
  }
  void lateral(cv::Mat img, const data::FrameLabel& l) { lateral_.emplace_back(std::move(img), l); }
  /// The recording ends: what waits is labelled with `last_speed`, the open sequence closed.
  void finish(double last_speed, const std::string& stop_cause) {
    while (!pending_.empty()) write_front(last_speed);
    if (writer_.sequence_open()) writer_.end_sequence(seg_.at_rest(), seg_.at_rest() ? stop_cause : "");
    if (seg_.at_rest() && !stop_cause.empty()) ++sum_.stops_by_cause[stop_cause];
    flush_lateral();
  }
  /// The next lap is its own episode: the sequence in progress ends with the lap.
  void end_episode(double last_speed, const std::string& stop_cause) {
    finish(last_speed, stop_cause);
    seg_ = data::StopSegmenter{};
  }
  [[nodiscard]] bool at_rest() const { return seg_.at_rest(); }

 private:
  void flush_lateral() {
    if (lateral_.empty()) return;
    writer_.begin_sequence(lateral_info_);
    for (auto& [img, l] : lateral_) writer_.add_frame(img, l);
    writer_.end_sequence(false, "");
    sum_.lateral_frames += lateral_.size();
    lateral_.clear();
  }
  void write_front(double label_speed) {
    Pending& p = pending_.front();
    p.label.label_speed_mps = label_speed;
    if (p.opens_sequence) {
      if (writer_.sequence_open()) {
        writer_.end_sequence(p.prev_ends_with_stop, p.prev_stop_cause);
        if (p.prev_ends_with_stop) ++sum_.stops_by_cause[p.prev_stop_cause.empty() ? "other" : p.prev_stop_cause];
        flush_lateral();
      }
      writer_.begin_sequence(p.info);
    }
    writer_.add_frame(p.img, p.label);
    pending_.pop_front();
  }

  data::DatasetWriter& writer_;
  std::size_t horizon_;
  RecordSummary& sum_;
  std::deque<Pending> pending_;
  std::vector<std::pair<cv::Mat, data::FrameLabel>> lateral_;
  data::SequenceInfo lap_info_, lateral_info_;
  data::StopSegmenter seg_;
  bool open_next_ = true, next_restart_ = false, prev_stop_ = false;
  std::string rest_cause_, prev_cause_;
};

/// The label fields every driver fills from the ground truth and the labelling expert.
data::FrameLabel state_label(const sim::GroundTruth& now, const sim::SimSession& session, const sim::ExpertDriver& expert,
                             double curvature_1pm, int lap) {
  data::FrameLabel l;
  l.t_s = now.t_s;
  l.speed_mps = now.ego.speed_mps;
  l.accel_mps2 = now.ego.accel_mps2;
  l.target_speed_mps = expert.target_speed_mps();
  l.curvature_1pm = curvature_1pm;
  l.steer_rad = now.ego.steer_angle_rad;
  l.s_m = now.ego_s_m;
  l.lateral_m = now.lateral_m;
  l.heading_err_rad = now.heading_error_rad;
  l.stop_cause = expert.stop_cause();
  l.stop_dist_m = l.stop_cause.empty() ? std::numeric_limits<double>::infinity() : std::max(0.0, expert.stop_distance_m());
  l.barrier_state = session.world().barrier_count() > 0 ? sim::to_string(session.scenario().barrier_state(0)) : "";
  l.lap = lap;
  l.scenario_id = scenario_id(session.scenario().plan());
  return l;
}

const std::string& style_of_lap(const RecordOptions& o, int lap) {
  return o.styles[static_cast<std::size_t>(lap - 1) % o.styles.size()];
}

/// The expert drives all laps in one session; its frames get the speed measured later.
void drive_expert(const sim::Track& track, const RecordOptions& o, data::DatasetWriter& writer, SequenceStream& out,
                  RecordSummary& sum) {
  sim::SimConfig cfg;
  cfg.seed = o.seed;
  sim::SimSession session(track, cfg);
  const double dt = cfg.physics_dt_s;
  const auto every = static_cast<std::uint64_t>(std::lround(1.0 / (o.camera_rate_hz * dt)));
  const auto lateral_every = o.lateral_aug && o.lateral_aug_per_s > 0
                                 ? static_cast<std::uint64_t>(std::lround(o.camera_rate_hz / o.lateral_aug_per_s))
                                 : 0;
  sim::CameraRenderer camera(track);
  int lap = 1;
  auto expert = std::make_unique<sim::ExpertDriver>(track, sim::driver_style(style_of_lap(o, lap)));
  auto begin_lap = [&](bool restart) {
    const std::uint64_t s = sim::mix_seed(o.seed, static_cast<std::uint64_t>(lap));
    camera.set_appearance(o.randomize_appearance ? sim::Appearance::draw(s) : sim::Appearance::neutral(s));
    data::SequenceInfo info;
    info.lap = lap;
    info.seed = s;
    info.style = expert->style().name;
    info.appearance_json = camera.appearance().to_json();
    data::SequenceInfo lateral_info = info;
    lateral_info.kind = "lateral_aug";
    out.begin_lap(info, lateral_info, restart);
  };
  begin_lap(false);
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
      expert = std::make_unique<sim::ExpertDriver>(track, sim::driver_style(style_of_lap(o, lap)));
      begin_lap(out.at_rest());
    }
    if (session.step_count() % every != 0) continue;
    const sim::GroundTruth now = session.ground_truth();
    const double v = now.ego.speed_mps;
    data::FrameLabel l = state_label(now, session, *expert, cmd.curvature_1pm, lap);
    if (o.on_frame) o.on_frame(now, l);
    cv::Mat img = camera.render(session.world(), frame_no++);
    cv::Mat lateral;
    data::FrameLabel lateral_label;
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
      lateral = camera.render(pose, sim::capture_scene(session.world(), track), frame_no + (1ull << 40));
      lateral_label = ll;
    }
    out.frame(std::move(img), l, expert->stop_cause(), /*labelled=*/false);
    if (!lateral.empty()) out.lateral(std::move(lateral), lateral_label);
  }
  out.finish(session.ground_truth().ego.speed_mps, expert->stop_cause());
  sum.sim_time_s = session.clock().now_s();
}

/// The networks drive (rt::SimRun under the supervisor and the safety driver), each lap its own
/// episode; the expert shadows the run (fed every step, its commands not executed) and labels
/// each camera frame the networks saw with what it would command there.
void drive_on_policy(const sim::Track& track, const RecordOptions& o, data::DatasetWriter& writer, SequenceStream& out,
                     RecordSummary& sum) {
  for (int lap = 1; lap <= o.laps && !sum.interrupted; ++lap) {
    rt::SimRunOptions ro;
    ro.policy = "net";
    ro.models_dir = o.models_dir;
    ro.speed_model = o.speed_model;
    ro.lateral_model = o.lateral_model;
    ro.seed = o.seed;
    ro.style = style_of_lap(o, lap);
    ro.car.op = rt::safety_driver_operator();
    ro.car.sim.first_lap = lap;
    rt::SimRun run(track, ro);
    const sim::SimConfig& cfg = run.session().config();
    sim::ExpertDriver expert(track, sim::driver_style(ro.style), cfg.vehicle);
    bool lap_open = false;
    for (;;) {
      if (o.should_stop && o.should_stop()) {
        sum.interrupted = true;
        break;
      }
      const sim::GroundTruth gt = run.session().ground_truth();
      const double achieved = run.session().world().ego_achieved_accel_mps2();
      const sim::ExpertDriver before = expert;  // the rollout starts from the expert as it is now
      const ActuatorCommand cmd = expert.drive(gt, cfg.physics_dt_s);
      // The label of the state the tick's frame (if one is due) shows: before the physics steps.
      data::FrameLabel l = state_label(gt, run.session(), expert, cmd.curvature_1pm, lap);
      const rt::TickRecord& tick = run.tick();
      if (tick.new_frame && !run.loop().frame().image.empty()) {
        if (!lap_open) {
          data::SequenceInfo info;
          info.lap = lap;
          info.seed = ro.seed;
          info.style = ro.style;
          info.appearance_json = run.car().camera().appearance_json();
          out.begin_lap(info, info, false);
          lap_open = true;
        }
        l.label_speed_mps = sim::expert_speed_after(before, gt, achieved, o.label_horizon_s, cfg.physics_dt_s, cfg.vehicle);
        if (tick.outputs->decision.active) ++sum.engaged_frames;
        if (o.on_frame) o.on_frame(gt, l);
        out.frame(run.loop().frame().image.clone(), l, expert.stop_cause(), /*labelled=*/true);
      }
      if (const auto& done = run.car().last_step().lap_finished) {
        ++sum.laps;
        if (done->valid()) ++sum.laps_valid;
        if (o.on_progress) o.on_progress({sum.laps, o.laps, writer.frames_written(), sum.sim_time_s + run.session().clock().now_s()});
        break;
      }
    }
    out.end_episode(run.session().ground_truth().ego.speed_mps, expert.stop_cause());
    sum.sim_time_s += run.session().clock().now_s();
  }
}

}  // namespace

RecordSummary record_dataset(const sim::Track& track, const std::string& out_dir, const RecordOptions& o) {
  if (const std::string e = o.validate(); !e.empty()) throw std::invalid_argument(e);
  data::DatasetMeta meta;
  meta.id = dataset_id(track.name(), o);
  meta.source = "sim";  // on-policy sets say so by their id (sim-dagger-...)
  meta.track = track.name();
  meta.seed = o.seed;
  meta.camera.rate_hz = o.camera_rate_hz;
  data::DatasetWriter writer(out_dir, meta);
  RecordSummary sum;
  sum.id = meta.id;
  const std::size_t horizon = static_cast<std::size_t>(std::lround(o.label_horizon_s * o.camera_rate_hz));
  SequenceStream out(writer, horizon, sum);
  if (o.policy == "net") drive_on_policy(track, o, writer, out, sum);
  else drive_expert(track, o, writer, out, sum);
  sum.sequences = writer.sequences().size();
  sum.frames = writer.frames_written();
  return sum;
}

}  // namespace sp::rec
