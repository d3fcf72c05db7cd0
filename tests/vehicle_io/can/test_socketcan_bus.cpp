// SocketCAN on vcan0: two sockets on the same interface exchange standard, extended and RTR
// frames. Runs only where vcan0 exists (modprobe vcan; ip link add vcan0 type vcan; ip link set
// up vcan0); elsewhere it skips with the reason.
#include <gtest/gtest.h>

#include "vehicle_io/can/socketcan_bus.h"

namespace sp::can {
namespace {

#define REQUIRE_VCAN0()                                                                 \
  if (!can_interface_exists("vcan0")) {                                                 \
    GTEST_SKIP() << "vcan0 not available: needs the vcan kernel module and "            \
                    "`ip link add dev vcan0 type vcan && ip link set up vcan0` (root)"; \
  }

TEST(CanSocketCan, MissingInterfaceIsAConfigurationError) {
  try {
    SocketCanBus bus("nosuchcan7");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchcan7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SocketCanBus(""), std::runtime_error);
}

TEST(CanSocketCan, ExchangesFramesOnVcan0) {
  REQUIRE_VCAN0();
  SocketCanBus tx("vcan0");
  SocketCanBus rx("vcan0");
  while (rx.receive()) {
  }  // drain traffic from others
  CanFrame std_frame;
  std_frame.id = 0x123;
  std_frame.dlc = 4;
  std_frame.data = {0xDE, 0xAD, 0xBE, 0xEF};
  CanFrame ext_frame;
  ext_frame.id = 0x12345678 & kExtendedIdMask;
  ext_frame.extended = true;
  ext_frame.dlc = 8;
  ext_frame.data = {1, 2, 3, 4, 5, 6, 7, 8};
  CanFrame rtr;
  rtr.id = 0x7FF;
  rtr.rtr = true;
  ASSERT_TRUE(tx.send(std_frame));
  ASSERT_TRUE(tx.send(ext_frame));
  ASSERT_TRUE(tx.send(rtr));
  std::vector<CanFrame> got;
  while (got.size() < 3 && rx.wait_readable(1000)) {
    if (auto f = rx.receive()) got.push_back(*f);
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], std_frame);
  EXPECT_EQ(got[1], ext_frame);
  EXPECT_EQ(got[2], rtr);
  EXPECT_FALSE(tx.receive().has_value()) << "own frames must not be received";
  EXPECT_FALSE(rx.controller_state().has_value()) << "vcan has no controller state";
  CanFrame bad;
  bad.id = 0x800;
  EXPECT_FALSE(tx.send(bad));
  EXPECT_EQ(tx.stats().send_failures, 1u);
}

}  // namespace
}  // namespace sp::can
