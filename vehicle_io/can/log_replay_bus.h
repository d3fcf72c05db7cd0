// A CanBus that plays a candump log (can-utils `candump -l` format) as what the bus delivers,
// on an injected clock: frames stamped up to now are received in log order, the log's first
// stamp being time 0 of the clock. Sent frames go to an optional candump writer stamped with
// the clock (so a `drive` run against a recorded car gives the commands it would have sent).
// This is how `speedpilot drive --can-log FILE` is tested where no vcan0 exists.
//
// Contract: the log is read line by line as time passes (constant memory); a malformed line
// is counted and skipped (bad_lines()), never a crash; exhausted() once the last frame was
// delivered. The clock, the input stream and the writer outlive the bus.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>

#include "common/clock.h"
#include "vehicle_io/can/can_bus.h"
#include "vehicle_io/can/candump_log.h"

namespace sp::can {

class LogReplayBus final : public CanBus {
 public:
  LogReplayBus(std::istream& log, std::string source, const Clock& clock, CandumpWriter* tx_log = nullptr,
               std::string interface = "can0");

  bool send(const CanFrame& frame) override;
  [[nodiscard]] std::optional<CanFrame> receive() override;
  [[nodiscard]] std::string name() const override { return interface_; }
  [[nodiscard]] BusStats stats() const override { return stats_; }

  [[nodiscard]] bool exhausted() const { return !pending_ && eof_; }
  [[nodiscard]] std::uint64_t bad_lines() const { return bad_lines_; }
  [[nodiscard]] const std::string& first_error() const { return first_error_; }

 private:
  void read_next();

  std::istream& log_;
  std::string source_;
  const Clock& clock_;
  CandumpWriter* tx_log_;
  std::string interface_;
  std::optional<LogEntry> pending_;
  std::int64_t t0_us_ = 0;
  bool have_t0_ = false;
  bool eof_ = false;
  std::uint64_t line_ = 0;
  std::uint64_t bad_lines_ = 0;
  std::string first_error_;
  BusStats stats_;
};

}  // namespace sp::can
