#include "track_sim/sim_session.h"

#include <algorithm>
#include <cmath>

#include "track_sim/rng.h"

namespace sp::sim {
namespace {

constexpr double kContactDebounce_s = 1.0;
/// Clear asphalt a start pose keeps around the car's footprint.
constexpr double kStartMargin_m = 0.25;
double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// Whether the car, placed `lateral_m` off the lane centre at `s_m` and turned `yaw_rad` from the
/// lane, has its footprint grown by `margin_m` on every side on the asphalt.
bool footprint_on_road(const Track& track, const VehicleParams& car, double s_m, double lateral_m,
                       double yaw_rad, double margin_m) {
  const auto corners = box_corners(track.point_at(s_m, track.lane_offset_m(s_m) + lateral_m),
                                   track.lane_heading_rad(s_m) + yaw_rad, car.length_m + 2 * margin_m,
                                   car.width_m + 2 * margin_m);
  return std::all_of(corners.begin(), corners.end(), [&](const Eigen::Vector2d& p) { return track.on_road(p, s_m); });
}

}  // namespace

SimSession::SimSession(const Track& track, const SimConfig& config)
    : track_(track),
      config_(config),
      world_(track, config.vehicle),
      scenario_(track, config.seed),
      laps_(track, lap_time_limit_s(track.length_m(), config.max_lap_time_s, config.min_mean_lap_speed_mps)) {
  double s0 = -1.5, lat0 = 0.0, yaw0 = 0.0;
  if (config_.randomize_start) {
    Rng rng(mix_seed(config_.seed, 0xC0FFEEull + static_cast<std::uint64_t>(config_.first_lap - 1)));
    s0 = -rng.uniform(1.0, 4.0);
    lat0 = rng.uniform(-0.4, 0.4);
    yaw0 = rng.uniform(-0.04, 0.04);
  }
  s0 = track_.centreline().wrap(s0);
  // The offset is drawn for a 4 m lane; on a narrow lane, or where the line sits in a turn, it
  // is shrunk until the car stands on the asphalt with a margin (a start is never off the road).
  for (int k = 0; k < 8 && lat0 != 0.0 &&
                  !footprint_on_road(track_, config_.vehicle, s0, lat0, yaw0, kStartMargin_m);
       ++k)
    lat0 = k == 7 ? 0.0 : lat0 / 2;
  world_.reset_ego(s0, track_.lane_offset_m(s0) + lat0, yaw0);
  laps_.start(0.0, s0, config_.first_lap);
  last_front_s_m_ = s0;
  scenario_.begin_lap(config_.first_lap, world_, s0, 0.0);
}

StepResult SimSession::step(const ActuatorCommand& cmd) {
  StepResult out;
  out.contacts = world_.step(cmd, config_.physics_dt_s);
  clock_.advance_s(config_.physics_dt_s);
  ++steps_;
  const double t = clock_.now_s();
  const VehicleState ego = world_.ego();
  const double s = world_.ego_s_m();
  scenario_.step(world_, t, s, ego.speed_mps);

  for (const Contact& c : out.contacts) {
    auto it = std::find(contact_names_.begin(), contact_names_.end(), c.object);
    std::size_t k = static_cast<std::size_t>(it - contact_names_.begin());
    if (it == contact_names_.end()) {
      contact_names_.push_back(c.object);
      last_contact_t_s_.push_back(-1e9);
    }
    if (t - last_contact_t_s_[k] > kContactDebounce_s)
      laps_.add_event(t, LapEvent::Kind::Collision, c.object);
    last_contact_t_s_[k] = t;
    last_collision_t_s_ = t;
  }

  // Recovery: standing still within 30 s of a crash. Whatever the command says: a car that
  // wants to move but is pinned, and a car whose supervisor holds it on the brakes nose-to-nose
  // with the obstacle (it would never move again), are both towed.
  const bool pinned = ego.speed_mps < 0.1 && t - last_collision_t_s_ < 30.0;
  if (!pinned) {
    stuck_since_t_s_ = -1.0;
  } else if (stuck_since_t_s_ < 0) {
    stuck_since_t_s_ = t;
  } else if (t - stuck_since_t_s_ >= config_.recover_after_s) {
    world_.reset_ego(s, track_.lane_offset_m(s), 0.0);
    stuck_since_t_s_ = -1.0;
    last_collision_t_s_ = -1e9;
    out.recovered = true;
  }

  // Barrier line crossings by the front bumper.
  const double front_s = std::fmod(s + config_.vehicle.length_m / 2, track_.length_m());
  for (std::size_t i = 0; i < track_.spec().barriers.size(); ++i) {
    const double bs = track_.spec().barriers[i].s_m;
    const double before = track_.centreline().forward_distance(last_front_s_m_, bs);
    const double after = track_.centreline().forward_distance(front_s, bs);
    if (before > 0 && after <= 0 && before < 5.0)
      laps_.barrier_crossed(t, i, scenario_.barrier_state(i) == BarrierState::Open);
  }
  last_front_s_m_ = front_s;

  LapValidator::Sample sample;
  sample.t_s = t;
  sample.s_m = s;
  sample.speed_mps = ego.speed_mps;
  for (const Eigen::Vector2d& p : world_.ego_corners())
    sample.all_corners_on_road = sample.all_corners_on_road && track_.on_road(p, s);
  out.lap_finished = laps_.update(sample);
  if (out.lap_finished) scenario_.begin_lap(laps_.laps_done() + 1, world_, s, t);
  return out;
}

GroundTruth SimSession::ground_truth() const {
  GroundTruth g;
  g.t_s = clock_.now_s();
  g.ego = world_.ego();
  g.ego_s_m = world_.ego_s_m();
  const PathProjection pr = track_.centreline().project(
      Eigen::Vector2d(g.ego.pose.x_m, g.ego.pose.y_m), g.ego_s_m, 4.0);
  g.lateral_m = pr.lateral_m - track_.lane_offset_m(pr.s_m);
  g.heading_error_rad = wrap_angle(g.ego.pose.yaw_rad - track_.lane_heading_rad(pr.s_m));
  g.hazards = scenario_.hazards(world_);
  return g;
}

}  // namespace sp::sim
