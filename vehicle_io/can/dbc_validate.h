// DBC validation, step 2 of 3: semantic checks on a parsed document.
//
// Errors (the file is refused, every error listed with its line): an id too wide for 29 bits,
// duplicate message ids or names, duplicate signal names in a message, a signal whose bits fall
// outside its message's dlc (0..64 bytes: CAN FD messages are carried), a zero factor, a
// multiplexed signal with no switch to select it, an SG_MUL_VAL_ whose switch is not a
// multiplexer (M / mNM) or whose chain loops, a float signal whose length is not 32/64.
// Warnings: a dlc of 9..64 bytes that is not a CAN FD length, several "M" switches with signals
// that have no SG_MUL_VAL_ (the first switch is taken), overlapping signals (alias signals on
// the same bits, as vw_mqb.dbc's PLA_01 has) and references to unknown messages or signals in
// CM_ / VAL_ / BA_ / SIG_VALTYPE_ / SG_MUL_VAL_ (real files carry stale ones). In strict mode
// the overlaps and dangling references are errors too. References to the skipped
// VECTOR__INDEPENDENT_SIG_MSG are silent.
//
// Each finding names what a lenient load drops to go on (dbc_load.h): the message, the signal,
// the SIG_VALTYPE_ or SG_MUL_VAL_ entry.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_parser.h"

namespace sp::can {

struct DbcValidateOptions {
  bool strict = false;   ///< overlapping signals and dangling references become errors
  bool lenient = false;  ///< errors become warnings; what they name is dropped (dbc_load.h)
};

inline constexpr std::size_t kNoIndex = static_cast<std::size_t>(-1);

struct DbcFinding {
  int line = 0;
  std::string reason;
  std::size_t message = kNoIndex;     ///< index into DbcDocument::messages to drop
  std::size_t signal = kNoIndex;      ///< with `message`: index of the signal to drop
  std::size_t value_type = kNoIndex;  ///< index into DbcDocument::value_types to drop
  std::size_t mux_entry = kNoIndex;   ///< index into DbcDocument::mux_values to drop
};

struct DbcValidation {
  std::vector<DbcFinding> errors;
  std::vector<DbcFinding> warnings;
};

/// How one multiplexed signal is selected: by which switch, for which raw values.
struct DbcMuxResolution {
  std::string switch_name;  ///< empty when nothing selects it
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  const DbcMuxValues* entry = nullptr;  ///< the SG_MUL_VAL_ used, if any
  std::size_t entry_index = kNoIndex;
};

/// The selection of signal `s` of `m` (kMultiplexed only): its SG_MUL_VAL_ entry if the
/// document has one, else the message's first "M" signal with the range [mN, mN].
[[nodiscard]] DbcMuxResolution resolve_mux(const DbcDocument& doc, const Message& m,
                                           const Signal& s);

/// Collects every problem; does not throw.
[[nodiscard]] DbcValidation check_dbc(const DbcDocument& doc, const DbcValidateOptions& options);

/// check_dbc(), then throws DbcError listing every error (the document's syntax errors
/// included). Returns the warnings (the document's own too) as "file:line: reason".
std::vector<std::string> validate_dbc(const DbcDocument& doc, const DbcValidateOptions& options);

}  // namespace sp::can
