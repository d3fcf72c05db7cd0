// The simulated car as a vehicle: the Box2D session, the driver in its seat (operator.h), its
// forward camera, its privileged sensors (range ray cast, perfect localisation) and its
// drive-by-wire gateway (which axes execute the system's requests, which the operator's own
// pedals and wheel). Both simulator ports drive it: in-process (sim_vehicle.h) and behind the
// CAN link (can_sim_vehicle.h), so the two differ only by the link.
//
// Per tick: sense() (the operator acts on what the car showed last tick; a frame every
// camera_period_steps), then drive(request): the gateway executes the enabled axes of the
// request and the operator's command on the others (the brake pedal is mechanical and wins over
// any acceleration request), records the supervisor's decisions as lap events, and steps the
// physics once.
//
// Contract: deterministic for (track, config, seed, script); never throws after construction.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "runtime/sim/operator.h"
#include "runtime/sim/sim_camera.h"
#include "runtime/vehicle_port.h"
#include "track_sim/sim_session.h"

namespace sp::rt {

struct SimCarConfig {
  sim::SimConfig sim;
  int camera_period_steps = 5;      ///< a frame every N physics steps (20 Hz at 100 Hz)
  double obstacle_range_m = 45.0;   ///< range sensor and object detector reach
  /// Report the privileged object list to the swept-path guard. Off by default: with it the
  /// guard's obstacle rule still turns the in-lane stop of the fault matrix's triangle case into
  /// a takeover request (open in issue 14); the lane corridor is always reported.
  bool report_objects = false;
  OperatorConfig op;

  [[nodiscard]] std::string validate() const;
};

class SimCar {
 public:
  /// Throws std::invalid_argument for a bad config or a missing camera.
  SimCar(const sim::Track& track, const SimCarConfig& config, std::unique_ptr<SimCamera> camera,
         std::optional<ScriptedOverride> script = std::nullopt);

  /// This tick's sensors and the operator's action.
  void sense();
  [[nodiscard]] const sim::GroundTruth& truth() const { return truth_; }
  [[nodiscard]] const OperatorAction& op() const { return op_; }
  [[nodiscard]] double obstacle_distance_m() const { return obstacle_m_; }
  /// A perfect object detector: the world's solid objects near the car, vehicle frame.
  [[nodiscard]] const sup::PerceivedObstacles& obstacles() const { return obstacles_; }
  [[nodiscard]] Localization localization() const;
  /// The frame captured this tick, if one was due (moved out).
  std::optional<CameraFrame> take_frame() { return std::exchange(frame_, std::nullopt); }

  /// The gateway executes `request` (command + enabled axes) with the operator's command on
  /// the other axes, records its events, and the physics steps once.
  const sim::StepResult& drive(const Actuation& request);

  [[nodiscard]] sim::SimSession& session() { return session_; }
  [[nodiscard]] const sim::SimSession& session() const { return session_; }
  [[nodiscard]] Operator& operator_model() { return operator_; }
  [[nodiscard]] const SimCamera& camera() const { return *camera_; }
  [[nodiscard]] const SimCarConfig& config() const { return config_; }
  [[nodiscard]] const ActuatorCommand& executed() const { return executed_; }
  [[nodiscard]] bool system_drives() const { return display_.system_drives; }
  [[nodiscard]] const sim::StepResult& last_step() const { return step_; }

 private:
  SimCarConfig config_;
  sim::SimSession session_;
  std::unique_ptr<SimCamera> camera_;
  Operator operator_;
  sim::GroundTruth truth_;
  OperatorAction op_;
  double obstacle_m_ = sup::kNoObstacle_m;
  sup::PerceivedObstacles obstacles_;
  std::optional<CameraFrame> frame_;
  std::uint64_t frame_seq_ = 0;
  CarDisplay display_;
  ActuatorCommand executed_;
  bool was_inside_stop_ = false;
  sim::StepResult step_;
};

}  // namespace sp::rt
