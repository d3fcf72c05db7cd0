// The deterministic heart of a control tick: supervisor -> controllers -> gate -> actuation mix.
// The behavior tree calls the three stages in order (supervise, control, gate); replay calls
// step() on logged inputs. Both see exactly the same code.
//
// Contract:
//   supervise(in)  Supervisor::step on in.supervisor.
//   control(in)    while the decision controls longitudinally: SpeedController on the decided
//                  target (emergency request = decision.forced_accel); otherwise the controller
//                  is reset to the measured accel so it resumes bumplessly. Same for lateral with
//                  limit_curvature (state reset to the measured curvature when inactive).
//   gate(in)       Supervisor::gate(decision, proposal); actuated = gated, with the operator's
//                  manual command on every axis the decision does not control.
// No clock, no randomness: the same inputs give the same outputs bit for bit.
#pragma once

#include "app/stack/tick_io.h"
#include "controllers/curvature_limiter.h"
#include "controllers/speed_controller.h"
#include "supervisor/supervisor.h"

namespace sp::app {

class ControlCore {
 public:
  ControlCore(const sup::SupervisorLimits& limits, ctl::SpeedController speed,
              const ctl::CurvatureLimits& curvature);

  const sup::SupervisorDecision& supervise(const TickInputs& in);
  void control(const TickInputs& in);  ///< control_speed + control_lateral
  void control_speed(const TickInputs& in);
  void control_lateral(const TickInputs& in);
  const ActuatorCommand& gate(const TickInputs& in);
  /// The three stages in order (what replay runs).
  const TickOutputs& step(const TickInputs& in);

  [[nodiscard]] const TickOutputs& outputs() const { return out_; }
  [[nodiscard]] const sup::Supervisor& supervisor() const { return supervisor_; }

 private:
  sup::Supervisor supervisor_;
  ctl::SpeedController speed_;
  ctl::CurvatureLimits curvature_limits_;
  ctl::CurvatureLimiterState curvature_state_;
  TickOutputs out_;
};

}  // namespace sp::app
