// DBC build, step 3 of 3, and the one-call loaders.
//
// build_database() attaches comments, value labels, value types, multiplexing (resolve_mux)
// and attributes to their messages, signals and nodes, reads each message's cycle time from
// BA_ "GenMsgCycleTime" (ms; the BA_DEF_DEF_ default applies where a message has none and the
// default is > 0), marks CAN FD messages (dlc > 8, or a VFrameFormat whose ENUM label contains
// "FD", e.g. StandardCAN_FD), and indexes the result. load_dbc_file() / parse_dbc_string() run
// parse -> validate -> build and throw one DbcError listing every error ("file:line: reason",
// one per line). With DbcValidateOptions::lenient they instead turn each error into a warning
// ("... (skipped)"), drop what it names (the statement, message or signal) and go on.
// A file larger than kMaxDbcBytes is refused before it is read.
#pragma once

#include <string>
#include <string_view>

#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/dbc_parser.h"
#include "vehicle_io/can/dbc_validate.h"

namespace sp::can {

inline constexpr std::size_t kMaxDbcBytes = 64u << 20;  ///< 64 MiB (the largest known: 0.8 MB)

[[nodiscard]] Database build_database(DbcDocument doc, std::vector<std::string> warnings);

[[nodiscard]] Database parse_dbc_string(std::string_view text, const std::string& source,
                                        const DbcValidateOptions& options = {});

/// Reads the file (DbcError with line 0 when it cannot be read) and parses it.
[[nodiscard]] Database load_dbc_file(const std::string& path,
                                     const DbcValidateOptions& options = {});

}  // namespace sp::can
