// candump's log format (can-utils `candump -l`, read by `canplayer` and `log2asc`), and the
// plain text candump prints to a terminal, read line by line in constant memory.
//
// Log lines (lib.c snprintf_canframe; candump.c):
//   (1436509052.249713) vcan0 123#DEADBEEF
//   (1436509052.249713)  can0 123#DEADBEEF         <- `candump -l can0 vcan0` pads names
//   (1436509052.249713) vcan0 12345678#0011 R      <- 8 id digits: extended; `-x`: R / T
//   (1436509052.269713) vcan0 123#R                <- remote frame; "123#R8": it asks 8 bytes
//   (1436509052.269713) vcan0 123#1122334455667788_C   <- raw DLC 9..F of an 8-byte frame
//   (1436509052.269713) vcan0 123##1AABBCC         <- CAN FD: flags nibble (BRS 1, ESI 2), data
//   (1436509052.249713123) vcan0 123#00            <- `candump -l -N`: nanoseconds
//   DROPCOUNT: dropped 3 CAN frames on 'can0' socket (total drops 3)
// The seconds may have any number of digits (`-t z` logs start at 000.000000). Ids are hex, 3
// digits standard, 8 extended; an 8-digit id with bit 29 set is an error frame (CAN_ERR_FLAG).
// Data is hex bytes, '.' separators allowed; 5-digit ids (CAN XL) are refused.
//
// Plain output (`candump can0`, lib.c snprintf_long_canframe), with the options that keep it
// parseable: -t a|d|z|A stamps, -x (RX/TX and the FD flags "B -"), -a (ASCII column), -e
// (error details on following lines starting with a tab: skipped), -8 ({F}: raw DLC):
//    can0  123   [4]  DE AD BE EF
//    (1436509052.249713)  can0  12345678   [2]  00 11
//    can0  RX B -  123  [12]  00 11 22 33 44 55 66 77 88 99 AA BB    <- FD: 2-digit length
//    can0  123   [4]  remote request
// A plain line without a stamp gets stamp 0; a date stamp (-t A) is read as UTC.
//
// The reader streams: one line (at most kMaxCandumpLineBytes) in memory at a time. A bad line
// is reported with its number and skipped, or stops the read in strict mode. What the writer
// writes is the log format, readable by log2asc and canplayer.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "vehicle_io/can/can_frame.h"

namespace sp::can {

inline constexpr std::size_t kMaxCandumpLineBytes = 4096;

struct LogEntry {
  std::int64_t stamp_us = 0;  ///< microseconds since the epoch of the log's clock
  std::string interface;
  CanFrame frame;
  std::uint16_t stamp_sub_us_ns = 0;  ///< nanoseconds past stamp_us (0..999), ns stamps only
  bool stamp_ns = false;              ///< the stamp had 9 fractional digits (`candump -N`)
  char direction = 0;                 ///< `candump -x`: 'R' received, 'T' sent, 0 unknown
  friend bool operator==(const LogEntry&, const LogEntry&) = default;
};

class CandumpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Seconds -> whole microseconds (rounded), the log's resolution.
[[nodiscard]] std::int64_t stamp_to_us(double stamp_s);

/// "(sec.usec) iface ID#DATA[ R|T]" without a newline (9 fraction digits for ns stamps).
[[nodiscard]] std::string format_candump_line(const LogEntry& entry);

/// Parses one log or plain line; on failure returns nullopt and sets `error` to the reason.
/// DROPCOUNT and blank lines are not frames: use CandumpReader for whole logs.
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

struct CandumpReadOptions {
  bool strict = false;  ///< stop (throw CandumpError) at the first bad line
};

struct CandumpReadStats {
  std::uint64_t lines = 0;
  std::uint64_t frames = 0;
  std::uint64_t bad_lines = 0;
  std::uint64_t dropcount_lines = 0;
  std::uint64_t dropped_frames = 0;  ///< sum of the DROPCOUNT lines' "dropped N"
};

/// Streams `in`: on_frame for each frame, on_bad_line("source:N: reason") for each bad line
/// (strict: throws CandumpError with that text instead). Blank lines, DROPCOUNT lines and
/// candump -e's tab-indented detail lines are not frames.
CandumpReadStats read_candump(std::istream& in, const std::string& source,
                              const CandumpReadOptions& options,
                              const std::function<void(const LogEntry&)>& on_frame,
                              const std::function<void(const std::string&)>& on_bad_line = {});

/// Reads every frame into memory (small logs, tests). Strict: throws at the first bad line.
[[nodiscard]] std::vector<LogEntry> read_candump_log(std::istream& in, const std::string& source);

}  // namespace sp::can
