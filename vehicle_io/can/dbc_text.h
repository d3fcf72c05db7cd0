// Human-readable text for the `speedpilot can dump DBC` and `can decode DBC LOG` commands, so
// the CLI only wires arguments to these functions.
//
// dump_dbc(): every message sorted by id (id in hex, name, dlc, sender, extended, CAN FD, cycle
// time, comment) followed by a table, one row per signal: start bit, length, byte order, sign,
// factor, offset, [min|max], unit, multiplexing (M, mN, mNM, "of SWITCH in ranges") and
// receivers, like cantools' dump; each column as wide as its widest cell.
// decode_log(): each candump line echoed in the log format, then "::" and the decoded message
// NAME(SIGNAL: value unit, ...); value labels (VAL_) are shown as the label. Unknown ids, remote
// frames ("remote request", no signals), frames whose dlc differs from the DBC and bad lines are
// marked, counted and returned, never fatal unless strict. The log is streamed (constant memory).
// Numbers are printed exactly: the shortest text that reads back as the same double (so 0.25
// prints 0.25, 0.0625 prints 0.0625), or the value on the factor's decimal grid when that is
// shorter (3 * 0.1 prints 0.3, not 0.30000000000000004).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::can {

[[nodiscard]] std::string dump_dbc(const Database& db);

/// Physical value, exactly (see above): "-0.2" for raw -200 with factor 0.001.
[[nodiscard]] std::string format_value(const Signal& s, double value);

/// "NAME(SIG: v unit, ...)" for one decoded frame.
[[nodiscard]] std::string format_decoded(const Message& m, const DecodeResult& decoded);

struct DecodeLogStats {
  std::uint64_t frames = 0;
  std::uint64_t decoded = 0;
  std::uint64_t unknown_id = 0;
  std::uint64_t dlc_mismatch = 0;
  std::uint64_t remote = 0;          ///< remote frames of a known message (not decoded)
  std::uint64_t bad_lines = 0;       ///< skipped (reported through on_bad_line)
  std::uint64_t dropped_frames = 0;  ///< DROPCOUNT lines' total
};

struct DecodeLogOptions {
  bool strict = false;  ///< throw CandumpError at the first bad line instead of skipping it
};

/// Streams a candump log from `log` and writes one decoded line per frame to `out`; bad lines
/// go to on_bad_line as "source:N: reason".
DecodeLogStats decode_log(const Database& db, std::istream& log, std::ostream& out,
                          const std::string& source = "log", const DecodeLogOptions& options = {},
                          const std::function<void(const std::string&)>& on_bad_line = {});

}  // namespace sp::can
