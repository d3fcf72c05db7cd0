// A car behind speedpilot's CAN link (assets/can/speedpilot.dbc) as the loop's vehicle: a real
// drive-by-wire car over SocketCAN, or the simulated car on the other end of a virtual bus.
//
// sense(t): drains the bus (every frame checked by the MessageChecker: counter, checksum, dlc,
// timeouts) and reports
//   SP_VEHICLE_SPEED  -> vehicle.speed (primary)   SP_WHEEL_SPEEDS -> second speed (mean)
//   SP_VEHICLE_MOTION -> accel, yaw rate, curvature
//   SP_DRIVER_INPUT   -> operator pedals, buttons, torque
//   SP_RANGE_SENSOR   -> obstacle distance         SP_LOCALIZATION -> localisation
//   message ages and error totals -> bus health (speed message and car heartbeat ages)
// A message never received, or reported invalid, is NaN / invalid: the supervisor faults on it.
// The camera is polled at the same time. actuate(a): the requests (accel, curvature, each with
// its enable) and the app heartbeat carrying the state, each sent on its DBC cycle with its
// rolling counter and checksum. shutdown(t): zero requests, both disabled, heartbeat
// "disengaged", sent once so the car drops to manual at once.
//
// Contract: never throws after construction; time comes from the injected clock.
#pragma once

#include <atomic>

#include "common/clock.h"
#include "runtime/camera_source.h"
#include "runtime/vehicle_port.h"
#include "vehicle_io/can/vehicle_can_nodes.h"

namespace sp::rt {

/// Supervisor's bus health from the receive-side checker: ages of SP_VEHICLE_SPEED and
/// SP_CAR_HEARTBEAT, counter / checksum error totals over every watched message.
[[nodiscard]] sup::BusHealth supervisor_bus_health(const can::BusHealth& health);
[[nodiscard]] can::AppState app_state(sup::State s);

class CanVehicle final : public VehiclePort {
 public:
  /// codec, bus, clock and camera (may be null: no camera) outlive the port.
  CanVehicle(const can::SpeedpilotCodec& codec, can::CanBus& bus, const Clock& clock, CameraSource* camera,
             double nominal_dt_s = 0.01);

  VehicleSample sense() override;
  void actuate(const Actuation& actuation) override;
  [[nodiscard]] bool finished() const override;

  /// Ends the run: disabled zero requests and a "disengaged" heartbeat, sent now.
  void shutdown();
  /// Asks finished() to answer true (e.g. from a SIGINT handler: async-signal-safe).
  void request_stop() { stop_.store(true); }

  [[nodiscard]] const can::AppCanNode& node() const { return node_; }
  [[nodiscard]] can::BusHealth health() const { return node_.health(clock_.now_s()); }

 private:
  can::AppCanNode node_;
  const Clock& clock_;
  CameraSource* camera_;
  double nominal_dt_s_;
  double last_t_s_ = -1.0;
  std::atomic<bool> stop_{false};
};

}  // namespace sp::rt
