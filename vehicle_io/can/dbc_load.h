// DBC build, step 3 of 3, and the one-call loaders.
//
// build_database() attaches comments, value labels, value types and attributes to their
// messages and signals, reads each message's cycle time from BA_ "GenMsgCycleTime" (ms; the
// BA_DEF_DEF_ default applies where a message has none and the default is > 0), and indexes
// the result. load_dbc_file() / parse_dbc_string() run parse -> validate -> build and throw
// DbcError ("file:line: reason") for anything malformed.
#pragma once

#include <string>
#include <string_view>

#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/dbc_parser.h"
#include "vehicle_io/can/dbc_validate.h"

namespace sp::can {

[[nodiscard]] Database build_database(DbcDocument doc, std::vector<std::string> warnings);

[[nodiscard]] Database parse_dbc_string(std::string_view text, const std::string& source,
                                        const DbcValidateOptions& options = {});

/// Reads the file (DbcError with line 0 when it cannot be read) and parses it.
[[nodiscard]] Database load_dbc_file(const std::string& path,
                                     const DbcValidateOptions& options = {});

}  // namespace sp::can
