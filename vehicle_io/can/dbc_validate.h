// DBC validation, step 2 of 3: semantic checks on a parsed document.
//
// Errors (the file is refused): dlc > 8 (CAN FD is not carried), an id too wide for its
// format, duplicate message ids or names, duplicate signal names in a message, a signal whose
// bits fall outside its message's dlc, a float signal whose length is not 32/64, a zero factor,
// multiplexed signals without exactly one multiplexer, extended multiplexing (mNM).
// Overlapping signals are an error in strict mode; otherwise a warning, because real files
// (vw_mqb.dbc's PLA_01) define alias signals on the same bits. References to unknown messages
// or signals in CM_ / VAL_ / BA_ / SIG_VALTYPE_ are warnings (real files carry stale ones).
#pragma once

#include <string>
#include <vector>

#include "vehicle_io/can/dbc_parser.h"

namespace sp::can {

struct DbcValidateOptions {
  bool strict = false;  ///< overlapping signals and dangling references become errors
};

struct DbcIssue {
  int line = 0;
  std::string reason;
};

struct DbcValidation {
  std::vector<DbcIssue> errors;
  std::vector<DbcIssue> warnings;
};

/// Collects every problem; does not throw.
[[nodiscard]] DbcValidation check_dbc(const DbcDocument& doc, const DbcValidateOptions& options);

/// check_dbc(), then throws DbcError naming the first error (and how many more there are).
/// Returns the warnings as "file:line: reason".
std::vector<std::string> validate_dbc(const DbcDocument& doc, const DbcValidateOptions& options);

}  // namespace sp::can
