#include "app/stack/driving_stack.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/stack/lap_events.h"
#include "app/stack/stack_nodes.h"
#include "controllers/speed_config_io.h"

namespace sp::app {

namespace {

const StackConfig& validated(const StackConfig& c) {
  if (const std::string e = c.validate(); !e.empty()) throw std::invalid_argument("StackConfig: " + e);
  return c;
}

}  // namespace

DrivingStack::DrivingStack(const sim::Track& track, const sim::SimConfig& sim_config,
                           const StackConfig& config, StackParts parts)
    : track_(track),
      config_(validated(config)),
      session_(track, sim_config),
      parts_(std::move(parts)),
      operator_(track, parts_.op),
      core_(config_.supervisor, ctl::make_speed_controller(config_.speed_controller_file), config_.curvature),
      factory_(session_.clock()) {
  if (!parts_.camera || !parts_.speed || !parts_.lateral)
    throw std::invalid_argument("DrivingStack: camera, speed and lateral policies are required");
  register_stack_nodes(factory_, *this);
  factory_.registerBehaviorTreeFromFile(config_.tree_file);
  tree_ = factory_.createMainTree();
  parts_.speed->reset();
  parts_.lateral->reset();
}

DrivingStack::~DrivingStack() = default;

const sim::StepResult& DrivingStack::tick() {
  actuated_ = false;
  tick_events_.clear();
  tree_.tickOnce();
  if (!actuated_) throw std::logic_error(config_.tree_file + ": the tree finished a tick without reaching Actuate");
  if (observer_) {
    TickRecord r;
    r.inputs = &in_;
    r.outputs = &core_.outputs();
    r.step = &step_;
    r.ego_s_m = session_.world().ego_s_m();
    r.new_frame = new_frame_;
    r.lap_events = tick_events_;
    observer_(r);
  }
  return step_;
}

sup::CurvaturePreview DrivingStack::curvature_ahead(double s_m, double speed_mps) const {
  const double preview = std::max(config_.preview_min_m, speed_mps * config_.preview_time_s);
  return sup::binding_curvature_ahead([&](double d) { return track_.lane_curvature_1pm(s_m + d); }, preview,
                                      config_.preview_step_m, config_.supervisor.speed);
}

void DrivingStack::sense() {
  const std::uint64_t step = session_.step_count();
  const double t_s = session_.clock().now_s();
  const sim::GroundTruth truth = session_.ground_truth();
  sup::SupervisorInput& si = in_.supervisor;
  in_.tick = step;
  si.t_s = t_s;
  si.dt_s = session_.config().physics_dt_s;
  si.vehicle = truth.ego;
  si.second_speed_mps = truth.ego.speed_mps;  // in-process: both sources read the sim
  const auto hit = session_.world().obstacle_ahead(config_.obstacle_range_m);
  si.obstacle_distance_m = hit ? hit->distance_m : sup::kNoObstacle_m;
  si.zone_speed_cap_mps = track_.speed_limit_mps(truth.ego_s_m);
  const sup::CurvaturePreview curve = curvature_ahead(truth.ego_s_m, truth.ego.speed_mps);
  si.path_curvature_1pm = curve.curvature_1pm;
  si.path_curvature_distance_m = curve.distance_m;
  si.bus = sup::BusHealth{};  // in-process vehicle: messages are always fresh
  const OperatorAction a = operator_.act(truth, core_.supervisor().state(), si.dt_s);
  si.op = a.input;
  in_.manual = a.manual;
  new_frame_ = step % static_cast<std::uint64_t>(config_.camera_period_steps) == 0;
  if (new_frame_) {
    frame_ = parts_.camera->capture(session_, frame_seq_ + 1);
    ++frame_seq_;
    si.frame.sequence = frame_seq_;
    si.frame.stamp_s = t_s;
    si.frame.content_hash = frame_content_hash(frame_);
  }
}

bool DrivingStack::bus_healthy() const {
  const sup::BusHealth& b = in_.supervisor.bus;
  const sup::BusWatchdogLimits& l = config_.supervisor.bus;
  return b.vehicle_msg_age_s < l.vehicle_msg_timeout_s && b.heartbeat_age_s < l.heartbeat_timeout_s;
}

bool DrivingStack::camera_healthy() const {
  const sup::FrameMeta& f = in_.supervisor.frame;
  return f.sequence > 0 && in_.supervisor.t_s - f.stamp_s <= config_.supervisor.camera.stale_age_s;
}

PolicyContext DrivingStack::policy_context() const {
  PolicyContext ctx;
  ctx.t_s = in_.supervisor.frame.stamp_s;
  ctx.dt_s = frame_seq_ <= 1 ? session_.config().physics_dt_s * config_.camera_period_steps
                             : ctx.t_s - last_policy_t_s_;
  ctx.vehicle = in_.supervisor.vehicle;
  ctx.truth = session_.ground_truth();
  return ctx;
}

double DrivingStack::run_speed_policy() {
  const PolicyContext ctx = policy_context();
  sup::NetworkOutputs& n = in_.supervisor.nets;
  n.target_speed_mps = parts_.speed->target_speed_mps(frame_, ctx);
  n.speed_stamp_s = ctx.t_s;
  return n.target_speed_mps;
}

double DrivingStack::run_lateral_policy() {
  const PolicyContext ctx = policy_context();
  sup::NetworkOutputs& n = in_.supervisor.nets;
  n.curvature_1pm = parts_.lateral->curvature_1pm(frame_, ctx);
  n.curvature_stamp_s = ctx.t_s;
  last_policy_t_s_ = ctx.t_s;
  return n.curvature_1pm;
}

sup::State DrivingStack::supervise() {
  const sup::SupervisorDecision& d = core_.supervise(in_);
  for (const sup::Event& e : d.events) {
    if (const auto kind = lap_event_kind(e.kind))
      tick_events_.push_back({e.t_s, *kind, std::string(sup::event_kind_name(e.kind)) + ": " + e.detail});
  }
  const bool inside = d.stop.inside && in_.supervisor.vehicle.speed_mps > 0.1;
  if (inside && !was_inside_stop_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "obstacle %.1f m < required %.1f m", d.stop.distance_m, d.stop.required_m);
    tick_events_.push_back({d.t_s, sim::LapEvent::Kind::StopDistanceViolation, buf});
  }
  was_inside_stop_ = inside;
  for (const sim::LapEvent& e : tick_events_) session_.laps().add_event(e.t_s, e.kind, e.detail);
  return d.state;
}

bool DrivingStack::operator_override() const {
  const sup::OperatorInput& op = in_.supervisor.op;
  return op.brake_pressed || op.cancel || op.gas_pressed ||
         std::abs(op.steer_torque_nm) > config_.supervisor.takeover.steer_override_torque_nm;
}

double DrivingStack::control_speed() {
  core_.control_speed(in_);
  return core_.outputs().proposed.accel_mps2;
}

double DrivingStack::control_lateral() {
  core_.control_lateral(in_);
  return core_.outputs().proposed.curvature_1pm;
}

void DrivingStack::operator_drives() { core_.control(in_); }

void DrivingStack::actuate() {
  const ActuatorCommand cmd = core_.gate(in_);
  step_ = session_.step(cmd);
  actuated_ = true;
}

std::string DrivingStack::active_branch() const {
  // For every Fallback ticked this tick, the child that answered SUCCESS.
  const std::uint64_t tick_start = tree_.lastTickStart();
  std::string out;
  for (const auto& node : tree_.nodes()) {
    if (node->registrationName() != "Fallback" || node->lastTickSeq() <= tick_start) continue;
    for (std::size_t i = 0; i < node->childrenCount(); ++i) {
      const bt::TreeNode* child = node->childAt(i);
      if (child && child->lastTickSeq() > tick_start && child->lastTickStatus() == bt::NodeStatus::SUCCESS) {
        out += (out.empty() ? "" : " | ") + node->name() + ": " + child->name();
        break;
      }
    }
  }
  return out;
}

}  // namespace sp::app
