#include "supervisor/bus_watchdog.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::sup {
namespace {

TEST(SupBusWatchdog, TimeoutsAndHeartbeat) {
  const BusWatchdogLimits l;
  BusWatchdog w(l);
  EXPECT_FALSE(w.update(0.01, BusHealth{0.01, 0.05, 0, 0}).any());
  EXPECT_TRUE(w.update(0.01, BusHealth{0.06, 0.05, 0, 0}).test(Fault::kVehicleMsgTimeout));
  EXPECT_TRUE(w.update(0.01, BusHealth{std::nan(""), 0.0, 0, 0}).test(Fault::kVehicleMsgTimeout));
  EXPECT_TRUE(w.update(0.01, BusHealth{0.0, 0.21, 0, 0}).test(Fault::kHeartbeatLost));
}

// Regression (review): a future-stamped message (negative age) counted as fresh.
TEST(SupBusWatchdog, FutureStampedMessagesAreTimeoutsNotFresh) {
  const BusWatchdogLimits l;  // future tolerance 5 ms
  BusWatchdog w(l);
  EXPECT_TRUE(w.update(0.01, BusHealth{-0.5, 0.0, 0, 0}).test(Fault::kVehicleMsgTimeout));
  EXPECT_TRUE(w.update(0.01, BusHealth{0.0, -0.01, 0, 0}).test(Fault::kHeartbeatLost));
  EXPECT_TRUE(w.update(0.01, BusHealth{-std::numeric_limits<double>::infinity(), 0.0, 0, 0})
                  .test(Fault::kVehicleMsgTimeout));
  EXPECT_FALSE(w.update(0.01, BusHealth{-0.004, -0.004, 0, 0}).any()) << "inside the tolerance";
}

TEST(SupBusWatchdog, IsolatedErrorsLeakAwayBurstsAreFaults) {
  const BusWatchdogLimits l;  // budget 3, leak 1/s
  BusWatchdog w(l);
  std::uint64_t total = 0;
  // One counter error per second: the bucket drains it each second -> never a fault.
  for (int k = 0; k < 1000; ++k) {
    if (k % 100 == 0) ++total;
    EXPECT_FALSE(w.update(0.01, BusHealth{0, 0, total, 0}).test(Fault::kCounterErrors)) << k;
  }
  // A burst: one per tick -> over the budget on the 4th.
  FaultSet f;
  int ticks = 0;
  while (!f.test(Fault::kCounterErrors) && ticks < 100) {
    f = w.update(0.01, BusHealth{0, 0, ++total, 0});
    ++ticks;
  }
  EXPECT_LE(ticks, 4);
  // Checksums use their own bucket.
  EXPECT_FALSE(f.test(Fault::kChecksumErrors));
  EXPECT_TRUE(w.update(0.01, BusHealth{0, 0, total, 10}).test(Fault::kChecksumErrors));
  EXPECT_GT(w.checksum_bucket(), l.error_budget);
  // The fault clears once the bucket drained (about 4 s for a level of ~4 at 1 /s).
  for (int k = 0; k < 1200; ++k) f = w.update(0.01, BusHealth{0, 0, total, 10});
  EXPECT_FALSE(f.any());
  EXPECT_EQ(w.counter_bucket(), 0.0);
}

TEST(SupBusWatchdog, TotalGoingDownRebaselinesAndBadDtDoesNotLeak) {
  BusWatchdog w(BusWatchdogLimits{});
  w.update(0.01, BusHealth{0, 0, 2, 0});
  EXPECT_FALSE(w.update(0.01, BusHealth{0, 0, 0, 0}).test(Fault::kCounterErrors));
  const double level = w.counter_bucket();
  w.update(std::nan(""), BusHealth{0, 0, 0, 0});
  EXPECT_EQ(w.counter_bucket(), level);
}

}  // namespace
}  // namespace sp::sup
