#include "app/faults/can_loop.h"

#include <algorithm>
#include <cmath>

#include "vehicle_io/can/dbc_load.h"
#include "controllers/speed_config_io.h"

namespace sp::app {
namespace {

/// Supervisor events that belong in the lap record, and as what.
std::optional<sim::LapEvent::Kind> lap_event_kind(sup::EventKind k) {
  switch (k) {
    case sup::EventKind::kEmergencyBrakeStart:
      return sim::LapEvent::Kind::EmergencyBrake;
    case sup::EventKind::kOperatorTakeover:
      return sim::LapEvent::Kind::Takeover;
    case sup::EventKind::kTakeoverRequest:
    case sup::EventKind::kMinimalRiskStop:
    case sup::EventKind::kCommandReplaced:
      return sim::LapEvent::Kind::Intervention;
    default:
      return std::nullopt;
  }
}

}  // namespace

CanLoop::CanLoop(const sim::Track& track, const LoopConfig& config,
                 std::optional<ScriptedOverride> script)
    : track_(track),
      config_(config),
      db_(std::make_unique<can::Database>(can::load_dbc_file(config.dbc_path, {.strict = true}))),
      codec_(std::make_unique<can::SpeedpilotCodec>(*db_)),
      bus_("vcan0"),
      car_end_(bus_.connect()),
      app_end_(bus_.connect()),
      app_rx_(std::make_unique<FaultyBus>(*app_end_, *db_)),
      session_(track, config.sim),
      expert_(track, sim::driver_style(config.driver_style)),
      perception_(config.perception),
      operator_(config.op, script),
      car_(std::make_unique<CarSide>(*codec_, *car_end_, 0.0)),
      app_(std::make_unique<AppSide>(*codec_, *app_rx_, 0.0, config.limits,
                                     ctl::make_speed_controller(config.speed_controller_path),
                                     config.curvature)) {}

CanLoop::~CanLoop() {
  bus_.set_tap(nullptr);
}

void CanLoop::set_tap(std::function<void(double, const can::CanFrame&)> tap) {
  if (!tap) {
    bus_.set_tap(nullptr);
    return;
  }
  bus_.set_tap(
      [this, tap = std::move(tap)](const can::CanFrame& f) { tap(session_.clock().now_s(), f); });
}

sup::CurvaturePreview CanLoop::preview_curvature(double s_m, double speed_mps) const {
  const double ahead_m =
      std::max(config_.curvature_preview_min_m, speed_mps * config_.curvature_preview_s);
  return sup::binding_curvature_ahead([&](double d) { return track_.lane_curvature_1pm(s_m + d); }, ahead_m,
                                      /*step_m=*/0.5, config_.limits.speed);
}

void CanLoop::record_events(const sup::SupervisorDecision& d) {
  for (const sup::Event& e : d.events) {
    if (auto kind = lap_event_kind(e.kind)) {
      session_.laps().add_event(e.t_s, *kind,
                                std::string(sup::event_kind_name(e.kind)) + ": " + e.detail);
    }
  }
}

const LoopTick& CanLoop::tick() {
  const double t = session_.clock().now_s();
  const double dt = config_.sim.physics_dt_s;
  const sim::GroundTruth truth = session_.ground_truth();
  const ActuatorCommand expert_cmd = expert_.drive(truth, dt);

  AppInputs inputs;
  inputs.perception = perception_.step(t, expert_.target_speed_mps(), expert_cmd.curvature_1pm);
  // Map + localisation: the app knows where it is on the track it drives.
  inputs.zone_speed_cap_mps = track_.speed_limit_mps(truth.ego_s_m);
  const sup::CurvaturePreview curve = preview_curvature(truth.ego_s_m, truth.ego.speed_mps);
  inputs.path_curvature_1pm = curve.curvature_1pm;
  inputs.path_curvature_distance_m = curve.distance_m;
  // The expert's path follower runs on the same localised pose: the map lateral fallback.
  inputs.map_follow_curvature_1pm = expert_cmd.curvature_1pm;

  const bool system_active = tick_.actuation.accel_by_app || tick_.actuation.steer_by_app;
  tick_.t_s = t;
  tick_.op = operator_.step(t, truth.ego.speed_mps, system_active, expert_cmd);
  tick_.actuation = car_->step(t, session_, tick_.op, car_faults_);
  record_events(app_->step(t, dt, inputs, hook_).decision);
  tick_.step = session_.step(tick_.actuation.command);
  tick_.ego = session_.world().ego();
  return tick_;
}

}  // namespace sp::app
