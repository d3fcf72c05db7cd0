// Vehicle-bus watchdog: message timeouts, missing actuator heartbeat, and rolling-counter /
// checksum errors as the I/O layer (CAN rx) counts them.
//
// Contract: update() once per tick. Ages are seconds since the last good message (the I/O
// layer measures them on the injected clock); a non-finite age, or one below
// -future_tolerance_s (a future-stamped message), is a timeout. Error totals are
// cumulative; each tick's increase goes into a leaky bucket that drains at error_leak_per_s,
// and the fault is active while the bucket holds more than error_budget. A total that goes
// down (I/O layer restarted) re-baselines without counting.
#pragma once

#include <cstdint>

#include "supervisor/faults.h"
#include "supervisor/limits.h"

namespace sp::sup {

struct BusHealth {
  double vehicle_msg_age_s = 0.0;        ///< age of the newest vehicle-state (speed) message
  double heartbeat_age_s = 0.0;          ///< age of the newest actuator heartbeat
  std::uint64_t counter_errors_total = 0;   ///< rolling-counter mismatches since start
  std::uint64_t checksum_errors_total = 0;  ///< checksum mismatches since start
};

class BusWatchdog {
 public:
  explicit BusWatchdog(const BusWatchdogLimits& limits) : limits_(limits) {}

  /// Faults: kVehicleMsgTimeout, kHeartbeatLost, kCounterErrors, kChecksumErrors.
  FaultSet update(double dt_s, const BusHealth& health);

  [[nodiscard]] double counter_bucket() const { return counter_.level; }
  [[nodiscard]] double checksum_bucket() const { return checksum_.level; }

 private:
  struct Bucket {
    std::uint64_t last_total = 0;
    double level = 0.0;
    void add(std::uint64_t total, double leak);
  };

  BusWatchdogLimits limits_;
  Bucket counter_;
  Bucket checksum_;
};

}  // namespace sp::sup
