// Injected time. Every simulated path reads time from a Clock, never from the wall clock,
// so a seeded run is reproducible tick for tick (STYLE.md item 8).
//
// SimClock counts integer microseconds so that 100 Hz steps never accumulate floating-point
// drift: after N steps of 10 ms, now_s() is exactly N * 0.01 up to one rounding.
#pragma once

#include <cassert>
#include <cstdint>

namespace sp {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Seconds since the clock's epoch (the start of the run for simulated clocks).
  [[nodiscard]] virtual double now_s() const = 0;
};

class SimClock final : public Clock {
 public:
  [[nodiscard]] double now_s() const override { return static_cast<double>(now_us_) * 1e-6; }
  [[nodiscard]] std::int64_t now_us() const { return now_us_; }
  void advance_us(std::int64_t dt_us) {
    assert(dt_us >= 0 && "time never runs backwards");
    now_us_ += dt_us;
  }
  void advance_s(double dt_s) { advance_us(static_cast<std::int64_t>(dt_s * 1e6 + 0.5)); }
  void reset() { now_us_ = 0; }

 private:
  std::int64_t now_us_ = 0;
};

}  // namespace sp
