// candump's log format (can-utils `candump -l`, read by `canplayer` and `log2asc`):
//
//   (1436509052.249713) vcan0 123#DEADBEEF
//   (1436509052.259713) vcan0 12345678#0011      <- 8 id digits: extended (29-bit) id
//   (1436509052.269713) vcan0 123#R              <- remote frame
//
// One frame per line: "(" seconds "." exactly 6 digits of microseconds ")" space interface
// space id "#" data. Ids are uppercase hex, 3 digits standard, 8 digits extended; an 8-digit
// id with bit 29 set is an error frame (CAN_ERR_FLAG). Data is 0..8 bytes of uppercase hex;
// the reader also accepts lowercase and '.' separators as can-utils does. CAN FD ("##") is
// refused. Timestamps are written from the stamp given (injected time), as microseconds.
//
// The reader throws CandumpError ("source:line: reason") at the first malformed line.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vehicle_io/can/can_frame.h"

namespace sp::can {

struct LogEntry {
  std::int64_t stamp_us = 0;  ///< microseconds since the epoch of the log's clock
  std::string interface;
  CanFrame frame;
  friend bool operator==(const LogEntry&, const LogEntry&) = default;
};

class CandumpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Seconds -> whole microseconds (rounded), the log's resolution.
[[nodiscard]] std::int64_t stamp_to_us(double stamp_s);

/// "(sec.usec) iface ID#DATA" without a newline.
[[nodiscard]] std::string format_candump_line(const LogEntry& entry);

/// Parses one line; on failure returns nullopt and sets `error` to the reason.
[[nodiscard]] std::optional<LogEntry> parse_candump_line(std::string_view line, std::string& error);

class CandumpWriter {
 public:
  explicit CandumpWriter(std::ostream& out) : out_(out) {}
  void write(double stamp_s, const std::string& interface, const CanFrame& frame);
  void write(const LogEntry& entry);
  [[nodiscard]] std::uint64_t lines() const { return lines_; }

 private:
  std::ostream& out_;
  std::uint64_t lines_ = 0;
};

/// Reads every line (empty lines are skipped). Throws CandumpError naming source and line.
[[nodiscard]] std::vector<LogEntry> read_candump_log(std::istream& in, const std::string& source);

}  // namespace sp::can
