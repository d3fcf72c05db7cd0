// VirtualBus: every other endpoint gets every frame in order, never its own; bounded queues
// count drops; malformed frames are refused and counted; the tap sees all traffic.
#include <gtest/gtest.h>

#include "vehicle_io/can/virtual_bus.h"

namespace sp::can {
namespace {

CanFrame frame(std::uint32_t id, std::uint8_t first_byte) {
  CanFrame f;
  f.id = id;
  f.dlc = 2;
  f.data[0] = first_byte;
  return f;
}

TEST(CanVirtualBus, BroadcastsInOrderToOtherEndpoints) {
  VirtualBus bus("vcan9");
  auto a = bus.connect();
  auto b = bus.connect();
  auto c = bus.connect();
  std::vector<CanFrame> tapped;
  bus.set_tap([&](const CanFrame& f) { tapped.push_back(f); });
  ASSERT_TRUE(a->send(frame(0x100, 1)));
  ASSERT_TRUE(b->send(frame(0x200, 2)));
  ASSERT_TRUE(a->send(frame(0x101, 3)));
  EXPECT_EQ(a->name(), "vcan9");
  ASSERT_EQ(a->pending(), 1u);
  EXPECT_EQ(a->receive()->id, 0x200u);
  EXPECT_FALSE(a->receive().has_value());
  EXPECT_EQ(b->receive()->id, 0x100u);
  EXPECT_EQ(b->receive()->id, 0x101u);
  EXPECT_FALSE(b->receive().has_value());
  EXPECT_EQ(c->receive()->data[0], 1);
  EXPECT_EQ(c->receive()->data[0], 2);
  EXPECT_EQ(c->receive()->data[0], 3);
  EXPECT_EQ(tapped.size(), 3u);
  EXPECT_EQ(a->stats().sent, 2u);
  EXPECT_EQ(c->stats().received, 3u);
}

TEST(CanVirtualBus, RefusesMalformedFramesAndClearsBytesPastDlc) {
  VirtualBus bus;
  auto a = bus.connect();
  auto b = bus.connect();
  CanFrame too_long = frame(0x100, 0);
  too_long.dlc = 9;
  EXPECT_FALSE(a->send(too_long));
  CanFrame wide_id = frame(0x800, 0);
  EXPECT_FALSE(a->send(wide_id));
  EXPECT_EQ(a->stats().send_failures, 2u);
  CanFrame junk = frame(0x100, 7);
  junk.data[5] = 0xEE;  // past dlc 2
  ASSERT_TRUE(a->send(junk));
  EXPECT_EQ(b->receive()->data[5], 0);
}

TEST(CanVirtualBus, BoundedQueueCountsDrops) {
  VirtualBus bus("vbus", 3);
  auto a = bus.connect();
  auto b = bus.connect();
  for (int i = 0; i < 5; ++i) a->send(frame(0x10, static_cast<std::uint8_t>(i)));
  EXPECT_EQ(b->pending(), 3u);
  EXPECT_EQ(b->stats().rx_dropped, 2u);
  EXPECT_EQ(b->receive()->data[0], 0);  // oldest kept
}

TEST(CanVirtualBus, EndpointsDetachOnDestruction) {
  VirtualBus bus;
  auto a = bus.connect();
  {
    auto b = bus.connect();
    EXPECT_EQ(bus.endpoint_count(), 2u);
  }
  EXPECT_EQ(bus.endpoint_count(), 1u);
  EXPECT_TRUE(a->send(frame(1, 1)));  // no dangling delivery
}

}  // namespace
}  // namespace sp::can
