// The closed loop "over CAN" without the networks: the simulated car (SimSession) and the
// control side talk only through a VirtualBus carrying assets/can/speedpilot.dbc frames.
//
//   car:  SimSession + CarSide (sensors -> bus, bus -> actuators) + SimOperator (driver seat)
//   app:  AppSide (bus -> supervisor -> controllers -> gate -> bus), fed by ExpertPerception
//         (the expert's target speed and curvature at 20 Hz standing in for the networks) and
//         the map at the localised arc length (zone cap, curvature preview)
//
// The app's receive side goes through a FaultyBus (bus faults), the SupervisorInput through an
// optional hook (perception faults), the car's sensors through CarSensorFaults. Supervisor
// events are recorded in the session's lap record. Everything on the bus can be tapped (for a
// candump log) with the injected time.
//
// Contract: tick() advances exactly one physics step; the same track, config, seed and faults
// give the same run. Construction throws on a bad DBC, controller file or config.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/virtual_bus.h"
#include "app/faults/app_side.h"
#include "app/faults/car_side.h"
#include "app/faults/expert_perception.h"
#include "app/faults/faulty_bus.h"
#include "app/faults/sim_operator.h"
#include "supervisor/speed_caps.h"
#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

namespace sp::app {

struct LoopConfig {
  std::string dbc_path = "assets/can/speedpilot.dbc";
  std::string speed_controller_path = "assets/controllers/speed_controller.yaml";
  std::string driver_style = "normal";  ///< the expert standing in for the networks
  sim::SimConfig sim;
  sup::SupervisorLimits limits;
  ctl::CurvatureLimits curvature;
  PerceptionConfig perception;
  OperatorConfig op;
  double curvature_preview_s = 3.0;      ///< path-curvature preview: this many seconds ahead
  double curvature_preview_min_m = 6.0;  ///< ... but at least this far
};

struct LoopTick {
  double t_s = 0.0;
  OperatorOutput op;
  CarActuation actuation;
  sim::StepResult step;
  VehicleState ego;  ///< after the step
};

class CanLoop {
 public:
  CanLoop(const sim::Track& track, const LoopConfig& config,
          std::optional<ScriptedOverride> script = std::nullopt);
  ~CanLoop();
  CanLoop(const CanLoop&) = delete;
  CanLoop& operator=(const CanLoop&) = delete;

  const LoopTick& tick();

  // --- fault injection ------------------------------------------------------------------
  void set_input_hook(AppSide::InputHook hook) { hook_ = std::move(hook); }
  [[nodiscard]] CarSensorFaults& car_faults() { return car_faults_; }
  [[nodiscard]] FaultyBus& app_rx() { return *app_rx_; }
  [[nodiscard]] SimOperator& operator_model() { return operator_; }
  /// Sees every frame put on the bus, with the tick's time.
  void set_tap(std::function<void(double t_s, const can::CanFrame&)> tap);

  // --- observation ----------------------------------------------------------------------
  [[nodiscard]] sim::SimSession& session() { return session_; }
  [[nodiscard]] const AppSide& app() const { return *app_; }
  [[nodiscard]] const CarSide& car() const { return *car_; }
  [[nodiscard]] const can::Database& database() const { return *db_; }
  [[nodiscard]] const can::VirtualBus& bus() const { return bus_; }
  [[nodiscard]] const sim::ExpertDriver& expert() const { return expert_; }
  [[nodiscard]] const LoopTick& last() const { return tick_; }

 private:
  [[nodiscard]] sup::CurvaturePreview preview_curvature(double s_m, double speed_mps) const;
  void record_events(const sup::SupervisorDecision& d);

  const sim::Track& track_;
  LoopConfig config_;
  std::unique_ptr<can::Database> db_;
  std::unique_ptr<can::SpeedpilotCodec> codec_;
  can::VirtualBus bus_;
  std::unique_ptr<can::VirtualBusEndpoint> car_end_;
  std::unique_ptr<can::VirtualBusEndpoint> app_end_;
  std::unique_ptr<FaultyBus> app_rx_;
  sim::SimSession session_;
  sim::ExpertDriver expert_;
  ExpertPerception perception_;
  SimOperator operator_;
  std::unique_ptr<CarSide> car_;
  std::unique_ptr<AppSide> app_;
  CarSensorFaults car_faults_;
  AppSide::InputHook hook_;
  LoopTick tick_;
};

}  // namespace sp::app
