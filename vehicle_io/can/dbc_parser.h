// DBC parser, step 1 of 3 (parse -> validate -> build; dbc_load.h runs all three).
//
// A small, faithful implementation of the DBC subset real files use (Vector's format as written
// by CANdb++, opendbc and cantools), written here because no Debian package offers a DBC parser.
// Understood: VERSION, NS_, BS_, BU_, BO_ (id with bit 31 = extended, name, dlc, sender),
// SG_ (name, multiplexer M / mN, start|length@order sign (factor,offset) [min|max] "unit"
// receivers), CM_ (all object kinds; strings may span lines), VAL_, VAL_TABLE_, BA_DEF_,
// BA_DEF_DEF_, BA_, SIG_VALTYPE_. Skipped cleanly up to their ';': BO_TX_BU_, EV_, SIG_GROUP_,
// SG_MUL_VAL_, ENVVAR_DATA_, SGTYPE_, CAT_*, FILTER, BA_*_REL_ and the other NS_ keywords.
//
// This step checks syntax only (tokens, numbers, ';' terminators) and throws DbcError with
// file, line and reason. It does not resolve references: that is validate_dbc()'s job.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "vehicle_io/can/dbc_database.h"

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
  std::vector<int> multiplexer_extended_lines;  ///< "mNM" indicators seen (refused by validate)
};

/// Splits a raw DBC message id into (id, extended): bit 31 marks a 29-bit id.
[[nodiscard]] constexpr std::pair<std::uint32_t, bool> split_dbc_id(std::uint64_t raw) {
  const bool ext = (raw & 0x80000000ull) != 0;
  return {static_cast<std::uint32_t>(raw & 0x7FFFFFFFull), ext};
}

/// Parses DBC text. `source` names it in errors. Throws DbcError on syntax errors.
[[nodiscard]] DbcDocument parse_dbc(std::string_view text, const std::string& source);

}  // namespace sp::can
