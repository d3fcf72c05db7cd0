#include "supervisor/bus_watchdog.h"

#include <algorithm>
#include <cmath>

namespace sp::sup {

void BusWatchdog::Bucket::add(std::uint64_t total, double leak) {
  const std::uint64_t fresh = total >= last_total ? total - last_total : 0;
  last_total = total;
  level = std::max(0.0, level - leak) + static_cast<double>(fresh);
}

FaultSet BusWatchdog::update(double dt_s, const BusHealth& health) {
  const double leak = std::isfinite(dt_s) && dt_s > 0.0 ? limits_.error_leak_per_s * dt_s : 0.0;
  counter_.add(health.counter_errors_total, leak);
  checksum_.add(health.checksum_errors_total, leak);

  // A negative age (message stamped in the future) cannot be trusted: a timeout, not fresh.
  const double future_s = limits_.future_tolerance_s;
  const auto timed_out = [future_s](double age_s, double limit_s) {
    return !(std::isfinite(age_s) && age_s >= -future_s && age_s <= limit_s);
  };
  FaultSet f;
  f.set(Fault::kVehicleMsgTimeout,
        timed_out(health.vehicle_msg_age_s, limits_.vehicle_msg_timeout_s));
  f.set(Fault::kHeartbeatLost, timed_out(health.heartbeat_age_s, limits_.heartbeat_timeout_s));
  f.set(Fault::kCounterErrors, counter_.level > limits_.error_budget);
  f.set(Fault::kChecksumErrors, checksum_.level > limits_.error_budget);
  return f;
}

}  // namespace sp::sup
