#include "vehicle_io/can/vehicle_can_nodes.h"

namespace sp::can {
namespace {

/// Assigns `slot` when `decoded` holds a value; used for the latest-good-frame caches.
template <typename T>
void keep(std::optional<T>& slot, std::optional<T> decoded) {
  if (decoded) slot = std::move(decoded);
}

}  // namespace

CyclicSender::Slot& CyclicSender::slot(const Message& m) {
  for (auto& s : slots_) {
    if (s.message == &m) return s;
  }
  slots_.push_back(Slot{&m, start_s_, 0});
  return slots_.back();
}

CarCanNode::CarCanNode(const SpeedpilotCodec& codec, CanBus& bus, double start_s,
                       MessageCheckerConfig config)
    : codec_(codec),
      bus_(bus),
      checker_(codec.database(), kVehicleNode, std::move(config)),
      sender_(bus, start_s) {}

void CarCanNode::step(double now_s, const CarOutputs& out) {
  poll(now_s);
  send_due(now_s, out);
}

void CarCanNode::poll(double now_s) {
  while (auto f = bus_.receive()) {
    if (checker_.check(*f, now_s) != FrameVerdict::kOk) continue;
    keep(accel_, codec_.decode_accel_request(*f));
    keep(steer_, codec_.decode_steer_request(*f));
    keep(heartbeat_, codec_.decode_app_heartbeat(*f));
  }
}

void CarCanNode::send_due(double now_s, const CarOutputs& out) {
  const SpeedpilotCodec& c = codec_;
  sender_.maybe_send(c.vehicle_speed, now_s,
                     [&](std::uint8_t n) { return c.encode_vehicle_speed(out.speed, n); });
  sender_.maybe_send(c.vehicle_motion, now_s,
                     [&](std::uint8_t n) { return c.encode_vehicle_motion(out.motion, n); });
  sender_.maybe_send(c.localization, now_s,
                     [&](std::uint8_t n) { return c.encode_localization(out.localization, n); });
  sender_.maybe_send(c.wheel_speeds, now_s,
                     [&](std::uint8_t n) { return c.encode_wheel_speeds(out.wheels, n); });
  sender_.maybe_send(c.driver_input, now_s,
                     [&](std::uint8_t n) { return c.encode_driver_input(out.driver, n); });
  sender_.maybe_send(c.range, now_s, [&](std::uint8_t n) { return c.encode_range(out.range, n); });
  sender_.maybe_send(c.car_heartbeat, now_s,
                     [&](std::uint8_t n) { return c.encode_car_heartbeat(out.state, n); });
}

AppCanNode::AppCanNode(const SpeedpilotCodec& codec, CanBus& bus, double start_s,
                       MessageCheckerConfig config)
    : codec_(codec),
      bus_(bus),
      checker_(codec.database(), kAppNode, std::move(config)),
      sender_(bus, start_s) {}

void AppCanNode::step(double now_s, const AppOutputs& out) {
  poll(now_s);
  send_due(now_s, out);
}

void AppCanNode::poll(double now_s) {
  while (auto f = bus_.receive()) {
    if (checker_.check(*f, now_s) != FrameVerdict::kOk) continue;
    keep(speed_, codec_.decode_vehicle_speed(*f));
    keep(wheels_, codec_.decode_wheel_speeds(*f));
    keep(motion_, codec_.decode_vehicle_motion(*f));
    keep(localization_, codec_.decode_localization(*f));
    keep(driver_, codec_.decode_driver_input(*f));
    keep(range_, codec_.decode_range(*f));
    keep(heartbeat_, codec_.decode_car_heartbeat(*f));
  }
}

void AppCanNode::send_due(double now_s, const AppOutputs& out) {
  const SpeedpilotCodec& c = codec_;
  sender_.maybe_send(c.accel_request, now_s, [&](std::uint8_t n) {
    return c.encode_accel_request(out.accel.accel_mps2, out.accel.enable, n);
  });
  sender_.maybe_send(c.steer_request, now_s, [&](std::uint8_t n) {
    return c.encode_steer_request(out.steer.curvature_1pm, out.steer.enable, n);
  });
  sender_.maybe_send(c.app_heartbeat, now_s,
                     [&](std::uint8_t n) { return c.encode_app_heartbeat(out.state, n); });
}

}  // namespace sp::can
