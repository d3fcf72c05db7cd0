// speedpilot.dbc loads strictly (no overlaps, no dangling references) and every typed message
// round-trips with a valid counter and checksum.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vehicle_io/can/checksum.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/message_checker.h"
#include "vehicle_io/can/speedpilot_messages.h"

namespace sp::can {
namespace {

class CanSpeedpilotMessages : public ::testing::Test {
 protected:
  Database db = load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  SpeedpilotCodec codec{db};
};

TEST_F(CanSpeedpilotMessages, DbcIsCleanAndEveryMessageHasCycleCounterAndChecksum) {
  EXPECT_TRUE(db.warnings.empty());
  EXPECT_EQ(db.messages.size(), 10u);  // + SP_VEHICLE_MOTION, SP_LOCALIZATION (the runtime's CAN port)
  for (const Message& m : db.messages) {
    EXPECT_TRUE(m.cycle_time_s.has_value()) << m.name;
    ASSERT_NE(m.find_signal("COUNTER"), nullptr) << m.name;
    EXPECT_EQ(m.find_signal("COUNTER")->length, 4) << m.name;
    ASSERT_NE(m.find_signal("CHECKSUM"), nullptr) << m.name;
    EXPECT_EQ(m.find_signal("CHECKSUM")->start_bit, (m.dlc - 1) * 8)
        << m.name << ": checksum is the last byte";
  }
  EXPECT_DOUBLE_EQ(*codec.accel_request.cycle_time_s, 0.010);
  EXPECT_DOUBLE_EQ(*codec.app_heartbeat.cycle_time_s, 0.100);
}

TEST_F(CanSpeedpilotMessages, TypedRoundTrips) {
  const auto accel = codec.encode_accel_request(-2.345, true, 7);
  ASSERT_TRUE(accel.ok());
  const auto a = codec.decode_accel_request(accel.frame);
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(a->accel_mps2, -2.345, 1e-9);
  EXPECT_TRUE(a->enable);
  EXPECT_EQ((accel.frame.data[2] >> 4) & 0x0F, 7);
  EXPECT_EQ(accel.frame.data[3], speedpilot_checksum(accel.frame, 3));
  EXPECT_FALSE(codec.decode_vehicle_speed(accel.frame).has_value()) << "wrong id accepted";

  const auto steer = codec.decode_steer_request(codec.encode_steer_request(-0.0123, true, 1).frame);
  EXPECT_NEAR(steer->curvature_1pm, -0.0123, 1e-5);
  EXPECT_EQ(codec.decode_app_heartbeat(codec.encode_app_heartbeat(AppState::kSoftDisable, 2).frame)
                ->state,
            AppState::kSoftDisable);
  EXPECT_EQ(
      codec.decode_car_heartbeat(codec.encode_car_heartbeat(DbwState::kOverride, 3).frame)->state,
      DbwState::kOverride);
  const auto v = codec.decode_vehicle_speed(codec.encode_vehicle_speed({11.11, true}, 4).frame);
  EXPECT_NEAR(v->speed_mps, 11.11, 0.005);
  EXPECT_TRUE(v->valid);
  const auto w =
      codec.decode_wheel_speeds(codec.encode_wheel_speeds({1.0, 2.0, 3.0, 81.0}, 5).frame);
  EXPECT_NEAR(w->fl_mps, 1.0, 0.005);
  EXPECT_NEAR(w->fr_mps, 2.0, 0.005);
  EXPECT_NEAR(w->rl_mps, 3.0, 0.005);
  EXPECT_NEAR(w->rr_mps, 81.0, 0.005);
  const auto d = codec.decode_driver_input(
      codec.encode_driver_input({true, false, true, false, 42.5, -3.21}, 6).frame);
  EXPECT_TRUE(d->brake_pressed);
  EXPECT_FALSE(d->gas_pressed);
  EXPECT_TRUE(d->engage_button);
  EXPECT_FALSE(d->cancel_button);
  EXPECT_DOUBLE_EQ(d->gas_pedal_pct, 42.5);
  EXPECT_NEAR(d->steer_torque_nm, -3.21, 1e-9);
  const auto r = codec.decode_range(codec.encode_range({57.25, true}, 15).frame);
  EXPECT_NEAR(r->distance_m, 57.25, 1e-9);
  EXPECT_TRUE(r->valid);
}

TEST_F(CanSpeedpilotMessages, ClampsOutOfRangeAndRefusesNonFinite) {
  const auto hard = codec.encode_accel_request(-50.0, true, 0);
  ASSERT_TRUE(hard.ok());
  EXPECT_EQ(hard.clamped, std::vector<std::string>{"ACCEL_REQ"});
  EXPECT_NEAR(codec.decode_accel_request(hard.frame)->accel_mps2, -10.0, 1e-9);
  EXPECT_FALSE(codec.encode_accel_request(std::nan(""), true, 0).ok());
  EXPECT_FALSE(codec.encode_vehicle_speed({std::numeric_limits<double>::infinity(), true}, 0).ok());
}

TEST_F(CanSpeedpilotMessages, EveryEncodedFramePassesTheChecker) {
  MessageChecker car(db, kVehicleNode);
  for (int i = 0; i < 40; ++i) {
    const auto n = static_cast<std::uint8_t>(i);
    EXPECT_EQ(car.check(codec.encode_accel_request(0.1 * i, true, n).frame, 0.01 * i),
              FrameVerdict::kOk);
  }
  EXPECT_EQ(car.snapshot(0.4).find("SP_ACCEL_REQUEST")->received_ok, 40u);
}

TEST(CanSpeedpilotCodec, RefusesADatabaseWithoutOurMessages) {
  const Database other = parse_dbc_string("BU_: X\nBO_ 1 FOO: 1 X\n", "other.dbc");
  try {
    SpeedpilotCodec codec(other);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("SP_ACCEL_REQUEST missing"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sp::can
