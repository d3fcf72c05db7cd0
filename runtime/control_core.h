// The deterministic heart of a control tick: supervisor -> controllers -> gate. Every command
// runs it: the behavior tree calls the stages (supervise, then the branch it chooses, then
// gate), replay calls step() on logged inputs, so the car, the simulator and replay execute
// exactly the same control law.
//
// Contract:
//   supervise(in)        Supervisor::step on in.supervisor.
//   control_speed(in)    while the decision controls longitudinally: SpeedController on the
//                        decided target (emergency request = decision.forced_accel).
//   control_lateral(in)  while the decision controls laterally: limit_curvature on the decided
//                        curvature. The supervisor picks its source (sup::LateralSource):
//                        LateralNet, or the map-path follower's (in.supervisor.
//                        fallback_curvature_1pm) during a perception fault and after the
//                        network steered into a swept-path conflict.
//   release(in)          the operator drives: the controllers are reset to the measured state
//                        (accel, curvature; 0 where not finite) so they resume bumplessly.
//                        control_* call it per axis when their axis is inactive.
//   gate(in)             Supervisor::gate(decision, proposal); the axes enabled are the
//                        decision's. After a forced acceleration the speed controller is reset
//                        to the gated command, so it resumes from what the car was sent.
// No clock, no randomness: the same inputs give the same outputs bit for bit.
#pragma once

#include "controllers/curvature_limiter.h"
#include "controllers/speed_controller.h"
#include "runtime/tick_io.h"
#include "supervisor/supervisor.h"

namespace sp::rt {

class ControlCore {
 public:
  ControlCore(const sup::SupervisorLimits& limits, ctl::SpeedController speed,
              const ctl::CurvatureLimits& curvature);

  const sup::SupervisorDecision& supervise(const TickInputs& in);
  void control_speed(const TickInputs& in);
  void control_lateral(const TickInputs& in);
  void release(const TickInputs& in);
  const TickOutputs& gate(const TickInputs& in);
  /// supervise, then control (the engaged branch) or release, then gate (what replay runs).
  const TickOutputs& step(const TickInputs& in);

  [[nodiscard]] const TickOutputs& outputs() const { return out_; }
  [[nodiscard]] const sup::Supervisor& supervisor() const { return supervisor_; }

 private:
  void release_speed(const VehicleState& v);
  void release_lateral(const VehicleState& v);

  sup::Supervisor supervisor_;
  ctl::SpeedController speed_;
  ctl::CurvatureLimits curvature_limits_;
  ctl::CurvatureLimiterState curvature_state_;
  TickOutputs out_;
};

}  // namespace sp::rt
