// DBC parser, step 1 of 3 (parse -> validate -> build; dbc_load.h runs all three).
//
// A small, faithful implementation of the DBC format real files use (Vector's format as written
// by CANdb++, opendbc and cantools), written here because no Debian package offers a DBC parser.
// Understood: VERSION, NS_, BS_, BU_, BO_ (id with bit 31 = extended, name, dlc 0..64 bytes,
// sender), SG_ (name, multiplexing M / mN / mNM, start|length@order sign (factor,offset)
// [min|max] "unit" receivers), CM_ (all object kinds; strings may span lines), VAL_,
// VAL_TABLE_, BA_DEF_ (ENUM labels kept), BA_DEF_DEF_, BA_ (on the database, BU_, BO_, SG_,
// EV_), SIG_VALTYPE_, SG_MUL_VAL_ (extended multiplexing). Parsed and ignored up to their ';':
// BO_TX_BU_, EV_ (environment variables), ENVVAR_DATA_, SIG_GROUP_ (signal groups), SGTYPE_,
// CAT_*, FILTER, BA_*_REL_ (relation attributes) and the other NS_ keywords.
// Names may start with a digit ("0_COUNTER", "2017_5"), as CANdb++ and opendbc write them.
// The pseudo-message VECTOR__INDEPENDENT_SIG_MSG (CANdb++'s holder of unplaced signals) is
// read and dropped; references to its id are ignored. An id above 0x7FF without bit 31 is read
// as a 29-bit extended id, with a warning (opendbc's GM and Honda files write them so).
//
// This step checks syntax only (tokens, numbers, ';' terminators). It reports every error with
// its line: after one, it skips to the next keyword that starts a line and goes on (a bad SG_
// loses that signal only). It does not resolve references: that is validate_dbc()'s job.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/dbc_error.h"

namespace sp::can {

struct DbcObjectRef {    ///< what a CM_ / BA_ statement is attached to
  std::string object;    ///< "" (database), "BU_", "BO_", "SG_", "EV_"
  std::uint32_t id = 0;  ///< for BO_ / SG_, without the extended flag
  bool extended = false;
  std::string name;  ///< node, signal or environment variable name
};

struct DbcComment {
  DbcObjectRef target;
  std::string text;
  int line = 0;
};

struct DbcChoices {
  std::uint32_t id = 0;
  bool extended = false;
  std::string signal;
  std::map<std::int64_t, std::string> labels;
  int line = 0;
};

struct DbcAttributeValue {
  std::string name;
  DbcObjectRef target;
  std::string value;  ///< number text or string contents
  int line = 0;
};

struct DbcMuxValues {  ///< SG_MUL_VAL_: which switch selects a signal, for which raw values
  std::uint32_t id = 0;
  bool extended = false;
  std::string signal;
  std::string switch_name;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  int line = 0;
};

struct DbcValueType {
  std::uint32_t id = 0;
  bool extended = false;
  std::string signal;
  int type = 0;  ///< 0 integer, 1 IEEE float, 2 IEEE double
  int line = 0;
};

/// Everything the parser read, references still unresolved.
struct DbcDocument {
  std::string source;
  std::string version;
  std::vector<std::string> nodes;
  std::vector<Message> messages;  ///< signals inline, comments/choices not yet attached
  std::vector<DbcComment> comments;
  std::vector<DbcChoices> choices;
  std::vector<AttributeDefinition> attribute_definitions;
  std::vector<DbcAttributeValue> attribute_values;
  std::vector<DbcValueType> value_types;
  std::map<std::string, std::string> value_tables;
  std::vector<DbcMuxValues> mux_values;
  std::vector<std::uint64_t> skipped_ids;  ///< raw ids of VECTOR__INDEPENDENT_SIG_MSG
  std::vector<DbcIssue> errors;            ///< syntax errors (the file is refused unless lenient)
  std::vector<DbcIssue> warnings;          ///< tolerated oddities
};

/// Splits a raw DBC message id into (id, extended): bit 31 marks a 29-bit id; an id wider than
/// 11 bits without it can only be an extended id and is read as one.
[[nodiscard]] constexpr std::pair<std::uint32_t, bool> split_dbc_id(std::uint64_t raw) {
  const auto id = static_cast<std::uint32_t>(raw & 0x7FFFFFFFull);
  const bool ext = (raw & 0x80000000ull) != 0 || id > 0x7FFu;
  return {id, ext};
}

/// Key of a raw id in DbcDocument::skipped_ids and the validators' maps.
[[nodiscard]] constexpr std::uint64_t dbc_id_key(std::uint32_t id, bool extended) {
  return (static_cast<std::uint64_t>(extended) << 32) | id;
}

/// Parses DBC text. `source` names it in messages. Never throws on bad syntax: the errors are
/// in DbcDocument::errors (at most kMaxDbcErrors).
[[nodiscard]] DbcDocument parse_dbc(std::string_view text, const std::string& source);

}  // namespace sp::can
