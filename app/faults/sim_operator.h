// The safety operator in the driver's seat, as a small scripted model.
//
//   - presses the engage button for 0.1 s at engage_at_s (pedals released);
//   - an optional scripted override: brake (firm brake, then drives: a takeover), gas (presses
//     the pedal for duration_s, then lets go), steer (holds torque and steers the lane for
//     duration_s, then lets go);
//   - otherwise hands off: it ignores takeover requests (the worst case the minimal-risk stop
//     exists for) and commands nothing;
//   - once the system controls neither axis while the car still rolls (>= drive_speed_mps)
//     after having been engaged, it drives (an operator does not let a car roll unsteered).
// When it acts, it drives like the expert (the expert's command is given to step()).
//
// Contract: step() is a pure function of its inputs and the model's own state; time is given.
#pragma once

#include <optional>

#include "vehicle_io/can/speedpilot_messages.h"
#include "common/vehicle_state.h"

namespace sp::app {

enum class OverrideKind { kBrake, kGas, kSteer };

struct ScriptedOverride {
  OverrideKind kind = OverrideKind::kBrake;
  double start_s = 0.0;
  double duration_s = 1.0;
};

struct OperatorConfig {
  double engage_at_s = 1.0;
  double engage_press_s = 0.1;
  double brake_mps2 = -3.0;      ///< firm operator brake of the brake override
  double gas_min_mps2 = 0.4;     ///< the gas override presses at least this much
  double steer_torque_nm = 3.0;  ///< torque held by the steer override (> 1.5 Nm threshold)
  double drive_speed_mps = 0.5;  ///< rolling with nobody in control above this: drive
};

struct OperatorOutput {
  can::DriverInput input;  ///< pedals, buttons and torque as the car's sensors report them
  ActuatorCommand manual;  ///< what the operator's pedals and wheel ask of the car
  bool driving = false;    ///< the operator has taken the car over for good
};

class SimOperator {
 public:
  explicit SimOperator(OperatorConfig config = {},
                       std::optional<ScriptedOverride> script = std::nullopt)
      : config_(config), script_(script) {}

  /// `system_active`: the car is executing an enabled request on at least one axis.
  OperatorOutput step(double t_s, double speed_mps, bool system_active,
                      const ActuatorCommand& expert);

  /// Schedules (or replaces) the scripted override, e.g. at a run-time chosen instant.
  void set_script(const ScriptedOverride& script) { script_ = script; }
  [[nodiscard]] const std::optional<ScriptedOverride>& script() const { return script_; }

 private:
  OperatorConfig config_;
  std::optional<ScriptedOverride> script_;
  bool was_engaged_ = false;
  bool driving_ = false;
};

}  // namespace sp::app
