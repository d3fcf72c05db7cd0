// The two ends of speedpilot's CAN link, so the simulator (or a test) can run "over CAN":
//   CarCanNode  - what the drive-by-wire gateway does: publishes speed, wheel speeds, driver
//                 input, range and its heartbeat; receives the app's requests and heartbeat.
//   AppCanNode  - what speedpilot does: publishes accel/steer requests and its heartbeat;
//                 receives everything the car publishes.
// Both check every received frame with a MessageChecker (counter, checksum, dlc, timeouts) and
// keep only frames that pass; each message is sent on its DBC cycle time with its own rolling
// counter. step(now_s, ...) is called every tick with injected time: it drains the bus, then
// sends what is due. Nothing blocks, nothing reads the wall clock.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "vehicle_io/can/can_bus.h"
#include "vehicle_io/can/message_checker.h"
#include "vehicle_io/can/speedpilot_messages.h"

namespace sp::can {

/// Sends each message on its cycle with a rolling counter.
class CyclicSender {
 public:
  CyclicSender(CanBus& bus, double start_s) : bus_(bus), start_s_(start_s) {}
  /// Sends the frame from `make(counter)` if `m` is due at now_s. Returns true when sent.
  template <typename Make>
  bool maybe_send(const Message& m, double now_s, Make&& make) {
    Slot& s = slot(m);
    if (now_s + 1e-9 < s.next_due_s) return false;
    const double cycle_s = m.cycle_time_s.value_or(0.0);
    s.next_due_s = (now_s - s.next_due_s > cycle_s) ? now_s + cycle_s : s.next_due_s + cycle_s;
    const EncodeResult r = make(s.counter);
    if (!r.ok()) {
      ++encode_failures_;
      return false;
    }
    s.counter = static_cast<std::uint8_t>((s.counter + 1) & 0x0Fu);
    return bus_.send(r.frame);
  }
  [[nodiscard]] std::uint64_t encode_failures() const { return encode_failures_; }

 private:
  struct Slot {
    const Message* message = nullptr;
    double next_due_s = 0.0;
    std::uint8_t counter = 0;
  };
  Slot& slot(const Message& m);

  CanBus& bus_;
  double start_s_;
  std::vector<Slot> slots_;
  std::uint64_t encode_failures_ = 0;
};

struct CarOutputs {  ///< what the car publishes
  VehicleSpeed speed;
  VehicleMotion motion;
  WheelSpeeds wheels;
  Localization localization;  ///< the car's localizer (a node of its own on a real car)
  DriverInput driver;
  RangeReading range;
  DbwState state = DbwState::kReady;
};

struct AppOutputs {  ///< what speedpilot publishes
  AccelRequest accel;
  SteerRequest steer;
  AppState state = AppState::kDisengaged;
};

class CarCanNode {
 public:
  CarCanNode(const SpeedpilotCodec& codec, CanBus& bus, double start_s,
             MessageCheckerConfig config = {});
  /// poll(now) then send_due(now, out).
  void step(double now_s, const CarOutputs& out);
  void poll(double now_s);                          ///< drains and checks the bus
  void send_due(double now_s, const CarOutputs& out);  ///< sends what is due at now_s

  // Latest frames that passed every check (nullopt until the first one).
  [[nodiscard]] const std::optional<AccelRequest>& accel_request() const { return accel_; }
  [[nodiscard]] const std::optional<SteerRequest>& steer_request() const { return steer_; }
  [[nodiscard]] const std::optional<AppHeartbeat>& app_heartbeat() const { return heartbeat_; }
  [[nodiscard]] BusHealth health(double now_s) const { return checker_.snapshot(now_s); }
  [[nodiscard]] std::uint64_t encode_failures() const { return sender_.encode_failures(); }

 private:
  const SpeedpilotCodec& codec_;
  CanBus& bus_;
  MessageChecker checker_;
  CyclicSender sender_;
  std::optional<AccelRequest> accel_;
  std::optional<SteerRequest> steer_;
  std::optional<AppHeartbeat> heartbeat_;
};

class AppCanNode {
 public:
  AppCanNode(const SpeedpilotCodec& codec, CanBus& bus, double start_s,
             MessageCheckerConfig config = {});
  /// poll(now) then send_due(now, out).
  void step(double now_s, const AppOutputs& out);
  void poll(double now_s);                          ///< drains and checks the bus
  void send_due(double now_s, const AppOutputs& out);  ///< sends what is due at now_s

  [[nodiscard]] const std::optional<VehicleSpeed>& vehicle_speed() const { return speed_; }
  [[nodiscard]] const std::optional<WheelSpeeds>& wheel_speeds() const { return wheels_; }
  [[nodiscard]] const std::optional<VehicleMotion>& vehicle_motion() const { return motion_; }
  [[nodiscard]] const std::optional<Localization>& localization() const { return localization_; }
  [[nodiscard]] const std::optional<DriverInput>& driver_input() const { return driver_; }
  [[nodiscard]] const std::optional<RangeReading>& range() const { return range_; }
  [[nodiscard]] const std::optional<CarHeartbeat>& car_heartbeat() const { return heartbeat_; }
  [[nodiscard]] BusHealth health(double now_s) const { return checker_.snapshot(now_s); }
  [[nodiscard]] std::uint64_t encode_failures() const { return sender_.encode_failures(); }

 private:
  const SpeedpilotCodec& codec_;
  CanBus& bus_;
  MessageChecker checker_;
  CyclicSender sender_;
  std::optional<VehicleSpeed> speed_;
  std::optional<WheelSpeeds> wheels_;
  std::optional<VehicleMotion> motion_;
  std::optional<Localization> localization_;
  std::optional<DriverInput> driver_;
  std::optional<RangeReading> range_;
  std::optional<CarHeartbeat> heartbeat_;
};

}  // namespace sp::can
