#include "runtime/sim/sim_car.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "runtime/sim/lap_events.h"

namespace sp::rt {

std::string SimCarConfig::validate() const {
  if (camera_period_steps < 1) return "camera_period_steps must be >= 1";
  if (!(std::isfinite(obstacle_range_m) && obstacle_range_m > 0.0)) return "obstacle_range_m must be > 0";
  if (!(std::isfinite(sim.physics_dt_s) && sim.physics_dt_s > 0.0)) return "sim.physics_dt_s must be > 0";
  return "";
}

namespace {
const SimCarConfig& validated(const SimCarConfig& c) {
  if (const std::string e = c.validate(); !e.empty()) throw std::invalid_argument("SimCarConfig: " + e);
  return c;
}
}  // namespace

SimCar::SimCar(const sim::Track& track, const SimCarConfig& config, std::unique_ptr<SimCamera> camera,
               std::optional<ScriptedOverride> script)
    : config_(validated(config)),
      session_(track, config_.sim),
      camera_(std::move(camera)),
      operator_(track, config_.op, script) {
  if (!camera_) throw std::invalid_argument("SimCar: a camera is required");
}

void SimCar::sense() {
  truth_ = session_.ground_truth();
  op_ = operator_.act(truth_, display_, config_.sim.physics_dt_s);
  const auto hit = session_.world().obstacle_ahead(config_.obstacle_range_m);
  obstacle_m_ = hit ? hit->distance_m : sup::kNoObstacle_m;
  // Object list: nearest first, those not behind the car, in its frame.
  const Pose2& p = truth_.ego.pose;
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  obstacles_.valid = config_.report_objects;
  obstacles_.stamp_s = truth_.t_s;
  obstacles_.count = 0;
  for (const auto& o : config_.report_objects
                           ? session_.world().obstacles_near({p.x_m, p.y_m}, config_.obstacle_range_m)
                           : std::vector<sim::World::ObstacleCircle>{}) {
    const double dx = o.centre.x() - p.x_m, dy = o.centre.y() - p.y_m;
    const double x = c * dx + s * dy, y = -s * dx + c * dy;
    if (x < -3.0) continue;
    obstacles_.items[static_cast<std::size_t>(obstacles_.count)] = {x, y, o.radius_m};
    if (++obstacles_.count == sup::kMaxObstacles) break;
  }
  if (session_.step_count() % static_cast<std::uint64_t>(config_.camera_period_steps) == 0) {
    CameraFrame f;
    f.sequence = ++frame_seq_;
    f.stamp_s = truth_.t_s;
    f.image = camera_->capture(session_, f.sequence);
    frame_ = std::move(f);
  }
}

Localization SimCar::localization() const {
  Localization l;
  l.valid = true;
  l.stamp_s = truth_.t_s;
  l.s_m = truth_.ego_s_m;
  l.lateral_m = truth_.lateral_m;
  l.heading_error_rad = truth_.heading_error_rad;
  return l;
}

const sim::StepResult& SimCar::drive(const Actuation& request) {
  // Drive-by-wire arbitration: the system's request on its enabled axes, the operator's own
  // command on the others; the brake pedal wins over any acceleration request.
  ActuatorCommand cmd;
  cmd.accel_mps2 = request.accel_enabled ? request.command.accel_mps2 : op_.manual.accel_mps2;
  cmd.curvature_1pm = request.steer_enabled ? request.command.curvature_1pm : op_.manual.curvature_1pm;
  bool accel_by_system = request.accel_enabled;
  if (op_.input.brake_pressed) {
    cmd.accel_mps2 = std::min(cmd.accel_mps2, op_.manual.accel_mps2);
    accel_by_system = false;
  }
  executed_ = cmd;
  display_.state = request.state;
  display_.takeover_request = request.takeover_request;
  display_.system_drives = accel_by_system || request.steer_enabled;

  sim::LapValidator& laps = session_.laps();
  for (const sup::Event& e : request.events) {
    if (const auto kind = lap_event_kind(e.kind))
      laps.add_event(e.t_s, *kind, std::string(sup::event_kind_name(e.kind)) + ": " + e.detail);
  }
  if (request.inside_stop_distance && !was_inside_stop_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "obstacle %.1f m < required %.1f m", request.stop_distance_m,
                  request.stop_required_m);
    laps.add_event(request.t_s, sim::LapEvent::Kind::StopDistanceViolation, buf);
  }
  was_inside_stop_ = request.inside_stop_distance;
  step_ = session_.step(cmd);
  return step_;
}

}  // namespace sp::rt
