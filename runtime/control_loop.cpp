#include "runtime/control_loop.h"

#include <cmath>
#include <stdexcept>

#include "common/fnv1a.h"
#include "controllers/speed_config_io.h"
#include "runtime/loop_nodes.h"

namespace sp::rt {
namespace {

const LoopConfig& validated(const LoopConfig& c) {
  if (const std::string e = c.validate(); !e.empty()) throw std::invalid_argument("LoopConfig: " + e);
  return c;
}

std::uint64_t content_hash(const cv::Mat& image) {
  Fnv1a h;
  if (image.isContinuous()) {
    h.add_bytes(image.data, image.total() * image.elemSize());
  } else {
    for (int r = 0; r < image.rows; ++r) h.add_bytes(image.ptr(r), image.cols * image.elemSize());
  }
  return h.value();
}

}  // namespace

ControlLoop::ControlLoop(const LoopConfig& config, VehiclePort& port, Policies policies, const MapView* map)
    : config_(validated(config)),
      port_(port),
      policies_(std::move(policies)),
      map_(map),
      core_(config_.supervisor, ctl::make_speed_controller(config_.speed_controller_file), config_.curvature),
      factory_(clock_) {
  if (!policies_.speed || !policies_.lateral)
    throw std::invalid_argument("ControlLoop: a speed and a lateral policy are required");
  register_loop_nodes(factory_, *this);
  factory_.registerBehaviorTreeFromFile(config_.tree_file);
  tree_ = factory_.createMainTree();
  policies_.speed->reset();
  policies_.lateral->reset();
}

ControlLoop::~ControlLoop() = default;

const TickRecord& ControlLoop::tick() {
  actuated_ = false;
  takeover_requested_ = false;
  tree_.tickOnce();
  if (!actuated_) throw std::logic_error(config_.tree_file + ": the tree finished a tick without reaching Actuate");
  record_.inputs = &in_;
  record_.outputs = &core_.outputs();
  record_.actuation = &actuation_;
  record_.sample = &sample_;
  record_.new_frame = new_frame_;
  if (observer_) observer_(record_);
  ++ticks_;
  return record_;
}

void ControlLoop::sense() {
  sample_ = port_.sense();
  clock_.t_s = sample_.t_s;
  sup::SupervisorInput& si = raw_.supervisor;
  raw_.tick = ticks_;
  si.t_s = sample_.t_s;
  si.dt_s = sample_.dt_s;
  si.vehicle = sample_.vehicle;
  si.second_speed_mps = sample_.second_speed_mps;
  si.obstacle_distance_m = sample_.obstacle_distance_m;
  si.op = sample_.op;
  si.bus = sample_.bus;
  const MapInputs m = map_inputs(map_, sample_.localization, sample_.vehicle.speed_mps, config_.map,
                                 config_.supervisor.speed);
  si.zone_speed_cap_mps = m.zone_speed_cap_mps;
  si.path_curvature_1pm = m.path_curvature_1pm;
  si.path_curvature_distance_m = m.path_curvature_distance_m;
  si.fallback_curvature_1pm = m.map_follow_curvature_1pm;
  si.corridor = m.corridor;
  si.obstacles = sample_.obstacles;
  new_frame_ = sample_.frame.has_value();
  if (new_frame_) {
    frame_ = std::move(*sample_.frame);
    sample_.frame.reset();
    si.frame.sequence = frame_.sequence;
    si.frame.stamp_s = frame_.stamp_s;
    si.frame.content_hash = content_hash(frame_.image);
  }
}

bool ControlLoop::bus_healthy() const {
  const sup::BusHealth& b = raw_.supervisor.bus;
  const sup::BusWatchdogLimits& l = config_.supervisor.bus;
  return b.vehicle_msg_age_s < l.vehicle_msg_timeout_s && b.heartbeat_age_s < l.heartbeat_timeout_s;
}

bool ControlLoop::camera_healthy() const {
  const sup::FrameMeta& f = raw_.supervisor.frame;
  return f.sequence > 0 && raw_.supervisor.t_s - f.stamp_s <= config_.supervisor.camera.stale_age_s;
}

PolicyContext ControlLoop::policy_context() const {
  PolicyContext ctx;
  ctx.t_s = frame_.stamp_s;
  ctx.dt_s = policy_ran_ ? ctx.t_s - last_policy_t_s_ : config_.first_policy_dt_s;
  ctx.vehicle = raw_.supervisor.vehicle;
  return ctx;
}

double ControlLoop::run_speed_policy() {
  const PolicyContext ctx = policy_context();
  sup::NetworkOutputs& n = raw_.supervisor.nets;
  n.target_speed_mps = policies_.speed->target_speed_mps(frame_.image, ctx);
  n.speed_stamp_s = ctx.t_s;
  return n.target_speed_mps;
}

double ControlLoop::run_lateral_policy() {
  const PolicyContext ctx = policy_context();
  sup::NetworkOutputs& n = raw_.supervisor.nets;
  n.curvature_1pm = policies_.lateral->curvature_1pm(frame_.image, ctx);
  n.curvature_stamp_s = ctx.t_s;
  last_policy_t_s_ = ctx.t_s;
  policy_ran_ = true;
  return n.curvature_1pm;
}

sup::State ControlLoop::supervise() {
  // What the supervisor reads this tick: the sensed inputs and the held policy outputs, edited
  // by the fault-injection hook on a copy (an injected fault never leaks into the next tick).
  in_ = raw_;
  if (hook_) hook_(in_.supervisor);
  return core_.supervise(in_).state;
}

bool ControlLoop::system_engaged() const { return core_.outputs().decision.engaged; }

bool ControlLoop::minimal_risk_active() const {
  const sup::State s = core_.outputs().decision.state;
  return s == sup::State::kSoftDisabling || s == sup::State::kMinimalRiskStop;
}

double ControlLoop::control_speed() {
  core_.control_speed(in_);
  return core_.outputs().proposed.accel_mps2;
}

double ControlLoop::control_lateral() {
  core_.control_lateral(in_);
  return core_.outputs().proposed.curvature_1pm;
}

void ControlLoop::release_controls() { core_.release(in_); }

void ControlLoop::actuate() {
  const TickOutputs& out = core_.gate(in_);
  const sup::SupervisorDecision& d = out.decision;
  actuation_ = Actuation{};
  actuation_.t_s = in_.supervisor.t_s;
  actuation_.command = out.gated;
  actuation_.accel_enabled = out.accel_enabled;
  actuation_.steer_enabled = out.steer_enabled;
  actuation_.state = d.state;
  actuation_.takeover_request = d.takeover_request || takeover_requested_;
  actuation_.events = d.events;
  actuation_.inside_stop_distance = d.stop.inside && std::isfinite(in_.supervisor.vehicle.speed_mps) &&
                                    in_.supervisor.vehicle.speed_mps > 0.1;
  actuation_.stop_distance_m = d.stop.distance_m;
  actuation_.stop_required_m = d.stop.required_m;
  port_.actuate(actuation_);
  actuated_ = true;
}

std::string ControlLoop::active_branch() const {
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

}  // namespace sp::rt
