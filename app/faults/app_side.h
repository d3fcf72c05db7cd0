// speedpilot's end of the CAN link, without the networks: the supervisor, the speed
// controller and the curvature limiter, fed by what arrives on the bus and by the (expert)
// perception, sending gated requests with counters and checksums.
//
// Per tick: drain the bus (AppCanNode) -> SupervisorInput (vehicle speed message = primary
// speed, mean wheel speed = second source, driver input = operator, range = obstacle distance,
// MessageChecker health = bus health) -> optional fault hook edits the input -> Supervisor::step
// -> controllers on the decision (SpeedController while longitudinal is active, reset when
// not; limit_curvature while lateral is active) -> Supervisor::gate -> requests enabled per
// axis as the decision says, app heartbeat carries the state.
// Lateral fallback: while a perception fault is active (camera_*, lateral_net_*) the lateral
// proposal follows the map path (AppInputs::map_follow_curvature_1pm) instead of the held
// network curvature: holding one curvature through the 3 s takeover countdown drives an arc
// off the lane in the chicane (the fault matrix found it). The gate still bounds it. AppCanNode
// drains and sends in one call, so the requests decided on tick k leave with tick k + 1's call (20
// ms from the speed frame to the car executing the request, with CarSide's one tick).
//
// Contract: deterministic, time injected; never throws after construction (bad bus data is a
// supervisor fault). A message never received gives NaN to the supervisor (a fault, never 0).
#pragma once

#include <functional>

#include "vehicle_io/can/vehicle_can_nodes.h"
#include "app/faults/expert_perception.h"
#include "controllers/curvature_limiter.h"
#include "controllers/speed_controller.h"
#include "supervisor/supervisor.h"

namespace sp::app {

/// What the app knows besides the bus: perception and the map at its localised position.
struct AppInputs {
  PerceptionSample perception;
  double zone_speed_cap_mps = sup::kNoZoneCap_mps;
  double path_curvature_1pm = 0.0;  ///< the binding curve ahead (sup::binding_curvature_ahead)
  double path_curvature_distance_m = 0.0;  ///< ... and its distance
  /// Lateral fallback: the curvature a map path follower asks for at the localised pose.
  double map_follow_curvature_1pm = 0.0;
};

struct AppTick {
  sup::SupervisorInput input;
  sup::SupervisorDecision decision;
  ActuatorCommand proposed;
  ActuatorCommand command;  ///< gated: what the requests carry
};

/// Supervisor's bus health from the receive-side checker: ages of SP_VEHICLE_SPEED and
/// SP_CAR_HEARTBEAT, counter / checksum error totals over every watched message.
[[nodiscard]] sup::BusHealth supervisor_bus_health(const can::BusHealth& health);

class AppSide {
 public:
  using InputHook = std::function<void(sup::SupervisorInput&)>;

  AppSide(const can::SpeedpilotCodec& codec, can::CanBus& bus, double start_s,
          const sup::SupervisorLimits& limits, ctl::SpeedController speed,
          const ctl::CurvatureLimits& curvature);

  const AppTick& step(double t_s, double dt_s, const AppInputs& inputs,
                      const InputHook& hook = nullptr);

  [[nodiscard]] const AppTick& last() const { return tick_; }
  [[nodiscard]] const sup::Supervisor& supervisor() const { return supervisor_; }
  [[nodiscard]] const can::AppCanNode& node() const { return node_; }
  [[nodiscard]] can::BusHealth health(double t_s) const { return node_.health(t_s); }

 private:
  sup::SupervisorInput build_input(double t_s, double dt_s, const AppInputs& inputs) const;
  ActuatorCommand control(const sup::SupervisorDecision& d, double speed_mps, double dt_s,
                          double map_follow_curvature_1pm);

  can::AppCanNode node_;
  sup::Supervisor supervisor_;
  ctl::SpeedController speed_;
  ctl::CurvatureLimits curvature_limits_;
  ctl::CurvatureLimiterState curvature_state_;
  AppTick tick_;
};

}  // namespace sp::app
