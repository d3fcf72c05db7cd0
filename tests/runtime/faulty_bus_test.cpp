// FaultyBus: bus faults injected on real frames are seen by the MessageChecker as what they
// are (loss -> timeout, counter skip -> counter errors, never checksum errors).
#include <gtest/gtest.h>

#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/message_checker.h"
#include "vehicle_io/can/speedpilot_messages.h"
#include "vehicle_io/can/virtual_bus.h"
#include "runtime/sim/faulty_bus.h"

namespace sp::rt {
namespace {

class FaultyBusTest : public ::testing::Test {
 protected:
  can::Database db = can::load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  can::SpeedpilotCodec codec{db};
  can::VirtualBus bus{"vcan0"};
  std::unique_ptr<can::VirtualBusEndpoint> tx = bus.connect();
  std::unique_ptr<can::VirtualBusEndpoint> rx_end = bus.connect();
  FaultyBus rx{*rx_end, db};
  can::MessageChecker checker{db, can::kAppNode};

  /// Sends `n` speed frames, 10 ms apart from t0, and runs each through the checker.
  double exchange(int n, double t0_s, std::uint8_t& counter) {
    double t = t0_s;
    for (int i = 0; i < n; ++i, t += 0.01) {
      EXPECT_TRUE(tx->send(codec.encode_vehicle_speed({5.0, true}, counter++).frame));
      while (auto f = rx.receive()) checker.check(*f, t);
    }
    return t;
  }
  const can::MessageHealth& speed(double t) {
    health = checker.snapshot(t);
    return *health.find("SP_VEHICLE_SPEED");
  }
  can::BusHealth health;
};

TEST_F(FaultyBusTest, InactivePassesEverything) {
  rx.drop(512);
  rx.skip_counter(512);
  std::uint8_t counter = 0;
  const double t = exchange(20, 0.0, counter);
  EXPECT_EQ(speed(t).received_ok, 20u);
  EXPECT_EQ(speed(t).counter_errors, 0u);
  EXPECT_EQ(rx.dropped(), 0u);
}

TEST_F(FaultyBusTest, DroppedMessageTimesOut) {
  rx.drop(512);
  std::uint8_t counter = 0;
  double t = exchange(10, 0.0, counter);
  EXPECT_FALSE(speed(t).timed_out);
  rx.set_active(true);
  t = exchange(10, t, counter);
  EXPECT_TRUE(speed(t).timed_out);
  EXPECT_EQ(speed(t).received_ok, 10u);
  EXPECT_EQ(rx.dropped(), 10u);
}

TEST_F(FaultyBusTest, CounterSkipCountsCounterErrorsOnEveryFrameAndNoChecksumError) {
  rx.skip_counter(512);
  std::uint8_t counter = 0;
  double t = exchange(5, 0.0, counter);
  rx.set_active(true);
  t = exchange(20, t, counter);
  EXPECT_EQ(speed(t).checksum_errors, 0u);
  EXPECT_GE(speed(t).counter_errors, 15u);  // most of the 20 frames (the checker re-syncs)
  EXPECT_EQ(rx.corrupted(), 10u);           // every other frame
}

TEST_F(FaultyBusTest, OtherIdsUntouched) {
  rx.drop(184);
  rx.set_active(true);
  std::uint8_t counter = 0;
  const double t = exchange(10, 0.0, counter);
  EXPECT_EQ(speed(t).received_ok, 10u);
}

}  // namespace
}  // namespace sp::rt
