// The CAN vehicle port on a virtual bus, against a hand-driven car node: no message means NaN
// (never a made-up 0), decoded messages fill the sample, requests carry their enables, and
// shutdown() sends disabled zero requests and a "disengaged" heartbeat.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/can/can_vehicle.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/virtual_bus.h"

namespace sp::rt {
namespace {

struct Rig {
  can::Database db = can::load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  can::SpeedpilotCodec codec{db};
  can::VirtualBus bus;
  std::unique_ptr<can::VirtualBusEndpoint> car_end = bus.connect();
  std::unique_ptr<can::VirtualBusEndpoint> app_end = bus.connect();
  SimClock clock;
  can::CarCanNode car{codec, *car_end, 0.0};
  CanVehicle vehicle{codec, *app_end, clock, nullptr};
};

TEST(CanVehicle, NothingReceivedIsNaNAndInvalidNeverZero) {
  Rig r;
  const VehicleSample s = r.vehicle.sense();
  EXPECT_TRUE(std::isnan(s.vehicle.speed_mps));
  EXPECT_TRUE(std::isnan(s.vehicle.accel_mps2));
  EXPECT_TRUE(std::isnan(s.second_speed_mps));
  EXPECT_TRUE(std::isnan(s.obstacle_distance_m));
  EXPECT_FALSE(s.localization.valid);
  EXPECT_TRUE(std::isinf(s.bus.vehicle_msg_age_s));
}

TEST(CanVehicle, DecodesTheCarsMessagesAndSendsEnabledRequests) {
  Rig r;
  can::CarOutputs out;
  out.speed = {7.25, true};
  out.motion = {-0.5, 0.1, 0.02};
  out.wheels = {7.2, 7.2, 7.3, 7.3};
  out.driver.gas_pressed = true;
  out.range = {33.5, true};
  out.localization = {120.5, -0.4, 0.01, true};
  r.car.send_due(0.0, out);
  const VehicleSample s = r.vehicle.sense();
  EXPECT_NEAR(s.vehicle.speed_mps, 7.25, 0.005);
  EXPECT_NEAR(s.vehicle.accel_mps2, -0.5, 0.001);
  EXPECT_NEAR(s.vehicle.curvature_1pm, 0.02, 1e-5);
  EXPECT_NEAR(s.second_speed_mps, 7.25, 0.005);
  EXPECT_TRUE(s.op.gas_pressed);
  EXPECT_NEAR(s.obstacle_distance_m, 33.5, 0.005);
  ASSERT_TRUE(s.localization.valid);
  EXPECT_NEAR(s.localization.s_m, 120.5, 0.005);
  EXPECT_NEAR(s.localization.lateral_m, -0.4, 0.005);
  EXPECT_EQ(s.bus.counter_errors_total, 0u);

  Actuation a;
  a.command = {1.25, -0.01};
  a.accel_enabled = true;
  a.state = sup::State::kEngaged;
  r.vehicle.actuate(a);
  r.car.poll(0.0);
  ASSERT_TRUE(r.car.accel_request().has_value());
  EXPECT_TRUE(r.car.accel_request()->enable);
  EXPECT_NEAR(r.car.accel_request()->accel_mps2, 1.25, 0.001);
  ASSERT_TRUE(r.car.steer_request().has_value());
  EXPECT_FALSE(r.car.steer_request()->enable);
  ASSERT_TRUE(r.car.app_heartbeat().has_value());
  EXPECT_EQ(r.car.app_heartbeat()->state, can::AppState::kEngaged);
}

TEST(CanVehicle, ShutdownSendsDisabledZeroRequestsAndADisengagedHeartbeat) {
  Rig r;
  Actuation a;
  a.command = {1.5, 0.02};
  a.accel_enabled = a.steer_enabled = true;
  a.state = sup::State::kEngaged;
  r.vehicle.actuate(a);
  r.car.poll(0.0);
  ASSERT_TRUE(r.car.accel_request()->enable);
  r.clock.advance_s(0.05);
  r.vehicle.shutdown();
  r.car.poll(0.05);
  EXPECT_FALSE(r.car.accel_request()->enable);
  EXPECT_EQ(r.car.accel_request()->accel_mps2, 0.0);
  EXPECT_FALSE(r.car.steer_request()->enable);
  EXPECT_EQ(r.car.steer_request()->curvature_1pm, 0.0);
  EXPECT_EQ(r.car.app_heartbeat()->state, can::AppState::kDisengaged);
  // The car's checker saw every frame in order: no counter or checksum error.
  for (const can::MessageHealth& m : r.car.health(0.05).messages) {
    EXPECT_EQ(m.counter_errors, 0u) << m.name;
    EXPECT_EQ(m.checksum_errors, 0u) << m.name;
  }
}

}  // namespace
}  // namespace sp::rt
