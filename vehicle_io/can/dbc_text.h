// Human-readable text for the `speedpilot can dump DBC` and `can decode DBC LOG` commands, so
// the CLI only wires arguments to these functions.
//
// dump_dbc(): every message sorted by id (id in hex, name, dlc, sender, cycle time, comment)
// followed by one row per signal: start bit, length, byte order, sign, factor, offset,
// [min|max], unit, receivers and multiplexing (M, or mN), like cantools' dump.
// decode_log(): each candump line echoed, then "::" and the decoded message
// NAME(SIGNAL: value unit, ...); value labels (VAL_) are shown as the label. Unknown ids and
// frames whose dlc differs from the DBC are marked, counted and returned, never fatal.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::can {

[[nodiscard]] std::string dump_dbc(const Database& db);

/// Physical value with as many decimals as the factor needs ("-0.200" for factor 0.001).
[[nodiscard]] std::string format_value(const Signal& s, double value);

/// "NAME(SIG: v unit, ...)" for one decoded frame.
[[nodiscard]] std::string format_decoded(const Message& m, const DecodeResult& decoded);

struct DecodeLogStats {
  std::uint64_t frames = 0;
  std::uint64_t decoded = 0;
  std::uint64_t unknown_id = 0;
  std::uint64_t dlc_mismatch = 0;
};

/// Reads a candump log from `log` (throws CandumpError on a malformed line) and writes one
/// decoded line per frame to `out`.
DecodeLogStats decode_log(const Database& db, std::istream& log, std::ostream& out,
                          const std::string& source = "log");

}  // namespace sp::can
