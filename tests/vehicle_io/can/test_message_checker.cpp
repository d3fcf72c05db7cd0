// MessageChecker on speedpilot.dbc: good streams pass; each corruption is counted under its
// own heading; timeouts follow the DBC cycle time on injected time.
#include <gtest/gtest.h>

#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/message_checker.h"
#include "vehicle_io/can/speedpilot_messages.h"

namespace sp::can {
namespace {

class CanMessageChecker : public ::testing::Test {
 protected:
  Database db = load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  SpeedpilotCodec codec{db};
  MessageChecker app{db, kAppNode};

  CanFrame speed(double v, std::uint8_t counter) {
    return codec.encode_vehicle_speed({v, true}, counter).frame;
  }
};

TEST_F(CanMessageChecker, WatchesWhatTheNodeReceives) {
  const BusHealth h = app.snapshot(0.0);
  EXPECT_NE(h.find("SP_VEHICLE_SPEED"), nullptr);
  EXPECT_NE(h.find("SP_RANGE_SENSOR"), nullptr);
  EXPECT_NE(h.find("SP_CAR_HEARTBEAT"), nullptr);
  EXPECT_EQ(h.find("SP_ACCEL_REQUEST"), nullptr);                 // our own tx
  EXPECT_TRUE(h.any_timed_out());                                 // nothing received yet
  EXPECT_DOUBLE_EQ(h.find("SP_VEHICLE_SPEED")->timeout_s, 0.05);  // 5 x 10 ms
  EXPECT_DOUBLE_EQ(h.find("SP_CAR_HEARTBEAT")->timeout_s, 0.5);   // 5 x 100 ms
}

TEST_F(CanMessageChecker, CountsEachKindOfError) {
  double t = 0.0;
  for (int i = 0; i < 20; ++i, t += 0.01) {
    ASSERT_EQ(app.check(speed(10.0, static_cast<std::uint8_t>(i)), t), FrameVerdict::kOk) << i;
  }
  CanFrame bad_crc = speed(10.0, 4);  // counter 20 % 16 = 4 expected
  bad_crc.data[0] ^= 0x01;
  EXPECT_EQ(app.check(bad_crc, t), FrameVerdict::kBadChecksum);
  EXPECT_EQ(app.check(speed(10.0, 4), t), FrameVerdict::kOk);  // checksum failure did not advance
  EXPECT_EQ(app.check(speed(10.0, 7), t), FrameVerdict::kBadCounter);  // 5, 6 lost
  EXPECT_EQ(app.check(speed(10.0, 8), t), FrameVerdict::kOk);          // re-synchronised
  EXPECT_EQ(app.check(speed(10.0, 8), t), FrameVerdict::kBadCounter);  // repeated
  CanFrame short_frame = speed(10.0, 9);
  short_frame.dlc = 3;
  EXPECT_EQ(app.check(short_frame, t), FrameVerdict::kMalformed);
  CanFrame unknown;
  unknown.id = 0x7FF;
  unknown.dlc = 8;
  EXPECT_EQ(app.check(unknown, t), FrameVerdict::kUnknownId);
  CanFrame bad_id;
  bad_id.id = 0x800;  // 12 bits in a standard frame
  EXPECT_EQ(app.check(bad_id, t), FrameVerdict::kMalformed);
  EXPECT_EQ(app.check(codec.encode_accel_request(1.0, true, 0).frame, t), FrameVerdict::kIgnored);

  const BusHealth h = app.snapshot(t);
  const MessageHealth& s = *h.find("SP_VEHICLE_SPEED");
  EXPECT_EQ(s.received_ok, 22u);
  EXPECT_EQ(s.checksum_errors, 1u);
  EXPECT_EQ(s.counter_errors, 2u);
  EXPECT_EQ(s.malformed, 1u);
  EXPECT_EQ(h.unknown_id, 1u);
  EXPECT_EQ(h.malformed, 2u);
  EXPECT_EQ(h.ignored, 1u);
  EXPECT_EQ(h.total_errors(), 1u + 2u + 2u + 1u);
  EXPECT_FALSE(s.timed_out);
}

TEST_F(CanMessageChecker, TimesOutFromTheCycleTimeOnInjectedTime) {
  ASSERT_EQ(app.check(speed(3.0, 0), 1.00), FrameVerdict::kOk);
  EXPECT_FALSE(app.snapshot(1.049).find("SP_VEHICLE_SPEED")->timed_out);
  const BusHealth late = app.snapshot(1.0501);
  EXPECT_TRUE(late.find("SP_VEHICLE_SPEED")->timed_out);
  EXPECT_NEAR(late.find("SP_VEHICLE_SPEED")->age_s, 0.0501, 1e-9);
  // After a timeout the counter restarts without an error.
  EXPECT_EQ(app.check(speed(3.0, 9), 2.0), FrameVerdict::kOk);
  EXPECT_EQ(app.snapshot(2.0).find("SP_VEHICLE_SPEED")->counter_errors, 0u);
}

TEST_F(CanMessageChecker, RejectsBadConfig) {
  MessageCheckerConfig c;
  c.timeout_cycles = 0.5;
  EXPECT_THROW(MessageChecker(db, kAppNode, c), std::invalid_argument);
}

}  // namespace
}  // namespace sp::can
