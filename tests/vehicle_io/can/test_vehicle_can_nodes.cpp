// Closed loop over the virtual bus: a point-mass car on one endpoint, a speed controller on
// the other, talking only through speedpilot.dbc frames. Every frame on both sides passes the
// MessageChecker (counter, checksum, dlc); the car reaches the target speed; faults injected on
// the bus are counted, and a silent app makes the car stop accepting requests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/vehicle_can_nodes.h"
#include "vehicle_io/can/virtual_bus.h"
#include "common/clock.h"

namespace sp::can {
namespace {

/// The car: v' = a, with `a` following the requested acceleration through a first-order lag.
/// It obeys only enabled requests while the app heartbeat is fresh; otherwise it coasts.
struct PointMassCar {
  double speed_mps = 0.0;
  double accel_mps2 = 0.0;
  static constexpr double kLag_s = 0.2;
  static constexpr double kCoast_mps2 = -0.3;

  void step(double dt_s, const CarCanNode& node, const BusHealth& health) {
    const MessageHealth* hb = health.find("SP_APP_HEARTBEAT");
    const MessageHealth* rq = health.find("SP_ACCEL_REQUEST");
    const bool commanded =
        node.accel_request() && node.accel_request()->enable && !hb->timed_out && !rq->timed_out;
    const double target = commanded ? node.accel_request()->accel_mps2 : kCoast_mps2;
    accel_mps2 += (target - accel_mps2) * dt_s / kLag_s;
    speed_mps = std::max(0.0, speed_mps + accel_mps2 * dt_s);
  }
  CarOutputs outputs() const {
    CarOutputs o;
    o.speed = {speed_mps, true};
    o.wheels = {speed_mps, speed_mps, speed_mps, speed_mps};
    o.range = {80.0, true};
    o.state = DbwState::kActive;
    return o;
  }
};

/// The controller: proportional on speed error, limited to comfort bounds.
AppOutputs control(const AppCanNode& node, double target_mps) {
  AppOutputs out;
  out.state = AppState::kEngaged;
  const double v = node.vehicle_speed() ? node.vehicle_speed()->speed_mps : 0.0;
  out.accel = {std::clamp(0.8 * (target_mps - v), -3.5, 2.0), node.vehicle_speed().has_value()};
  return out;
}

class CanClosedLoop : public ::testing::Test {
 protected:
  Database db = load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  SpeedpilotCodec codec{db};
  VirtualBus bus{"vcan0"};
  std::unique_ptr<VirtualBusEndpoint> car_end = bus.connect();
  std::unique_ptr<VirtualBusEndpoint> app_end = bus.connect();
  SimClock clock;
  CarCanNode car_node{codec, *car_end, 0.0};
  AppCanNode app_node{codec, *app_end, 0.0};
  PointMassCar car;
  static constexpr std::int64_t kTick_us = 10000;  // 100 Hz

  void tick(double target_mps) {
    const double t = clock.now_s();
    car_node.step(t, car.outputs());
    app_node.step(t, control(app_node, target_mps));
    car.step(kTick_us * 1e-6, car_node, car_node.health(t));
    clock.advance_us(kTick_us);
  }
};

TEST_F(CanClosedLoop, ReachesTargetSpeedWithEveryFrameChecked) {
  constexpr double kTarget_mps = 10.0;
  for (int i = 0; i < 3000; ++i) {  // 30 s
    tick(kTarget_mps);
    if (i < 20) continue;  // the first frames of each side are still in flight
    const double t = clock.now_s();
    const BusHealth app_h = app_node.health(t);
    const BusHealth car_h = car_node.health(t);
    ASSERT_EQ(app_h.total_errors(), 0u) << "t=" << t;
    ASSERT_EQ(car_h.total_errors(), 0u) << "t=" << t;
    ASSERT_FALSE(app_h.any_timed_out()) << "t=" << t;
    ASSERT_FALSE(car_h.any_timed_out()) << "t=" << t;
  }
  EXPECT_NEAR(car.speed_mps, kTarget_mps, 0.05);
  EXPECT_NEAR(app_node.vehicle_speed()->speed_mps, kTarget_mps, 0.06);  // 0.01 m/s resolution
  // Cycle times are honoured: 30 s of 10 ms speed frames, 100 ms heartbeats, all accepted.
  const BusHealth h = app_node.health(clock.now_s());
  EXPECT_NEAR(static_cast<double>(h.find("SP_VEHICLE_SPEED")->received_ok), 3000.0, 2.0);
  EXPECT_NEAR(static_cast<double>(h.find("SP_WHEEL_SPEEDS")->received_ok), 1500.0, 2.0);
  EXPECT_NEAR(static_cast<double>(h.find("SP_CAR_HEARTBEAT")->received_ok), 300.0, 2.0);
  EXPECT_NEAR(
      static_cast<double>(car_node.health(clock.now_s()).find("SP_APP_HEARTBEAT")->received_ok),
      300.0, 2.0);
  EXPECT_EQ(car_end->stats().rx_dropped + app_end->stats().rx_dropped, 0u);
  EXPECT_EQ(car_node.encode_failures() + app_node.encode_failures(), 0u);
}

TEST_F(CanClosedLoop, InjectedFaultsAreCountedNotFatal) {
  auto attacker = bus.connect();
  for (int i = 0; i < 200; ++i) tick(5.0);
  // A replayed speed frame (stale counter), a corrupted one, garbage and an unknown id.
  CanFrame replay = codec.encode_vehicle_speed({99.0, true}, 0).frame;
  attacker->send(replay);
  CanFrame corrupt = codec.encode_vehicle_speed({1.0, true}, 3).frame;
  corrupt.data[1] ^= 0x40;
  attacker->send(corrupt);
  CanFrame unknown;
  unknown.id = 0x555;
  unknown.dlc = 8;
  attacker->send(unknown);
  CanFrame truncated = codec.encode_range({5.0, true}, 1).frame;
  truncated.dlc = 1;
  attacker->send(truncated);
  for (int i = 0; i < 5; ++i) tick(5.0);
  const BusHealth h = app_node.health(clock.now_s());
  EXPECT_GE(h.find("SP_VEHICLE_SPEED")->counter_errors, 1u);
  EXPECT_EQ(h.find("SP_VEHICLE_SPEED")->checksum_errors, 1u);
  EXPECT_EQ(h.unknown_id, 1u);
  EXPECT_EQ(h.find("SP_RANGE_SENSOR")->malformed, 1u);
  EXPECT_LT(app_node.vehicle_speed()->speed_mps, 20.0) << "a frame that failed its checks was used";
}

TEST_F(CanClosedLoop, SilentAppTimesOutAndTheCarCoasts) {
  for (int i = 0; i < 500; ++i) tick(8.0);
  const double cruising = car.speed_mps;
  ASSERT_GT(cruising, 6.0);
  // The app stops sending: only the car steps now.
  for (int i = 0; i < 300; ++i) {
    const double t = clock.now_s();
    car_node.step(t, car.outputs());
    car.step(kTick_us * 1e-6, car_node, car_node.health(t));
    clock.advance_us(kTick_us);
  }
  const BusHealth h = car_node.health(clock.now_s());
  EXPECT_TRUE(h.find("SP_APP_HEARTBEAT")->timed_out);
  EXPECT_TRUE(h.find("SP_ACCEL_REQUEST")->timed_out);
  EXPECT_NEAR(h.find("SP_ACCEL_REQUEST")->age_s, 3.0, 0.02);
  EXPECT_LT(car.speed_mps, cruising - 0.5);
}

}  // namespace
}  // namespace sp::can
