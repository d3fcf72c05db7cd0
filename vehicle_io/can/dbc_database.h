// The DBC data model: what a loaded database offers to the codec, the checker and the dump.
//
// A Database is immutable after build (dbc_build.h) and has been validated (dbc_validate.h):
// every signal fits its message's dlc, multiplexed signals have exactly one multiplexer, and
// every message id is unique. Ids are stored without the DBC's bit-31 "extended" flag; the
// flag lives in Message::extended. A message longer than 8 bytes, or one whose VFrameFormat
// attribute names a CAN FD format, is a CAN FD message (Message::fd, dlc up to 64 bytes).
//
// Multiplexing: "M" marks a multiplexer (switch), "mN" a signal present when its switch's raw
// value is N, "mNM" both. With SG_MUL_VAL_ (extended multiplexing) a multiplexed signal names
// its switch and the raw value ranges selecting it; without it, the switch is the message's
// one "M" signal and the range is [N, N]. Signal::mux_switch / mux_ranges always hold the
// resolved form after build.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sp::can {

enum class ByteOrder { kIntel, kMotorola };  ///< DBC @1 (little endian) / @0 (big endian)
enum class ValueType { kInteger, kFloat32, kFloat64 };     ///< SIG_VALTYPE_ 0/1/2
enum class MuxRole { kNone, kMultiplexer, kMultiplexed };  ///< plain, "M", "mN"

struct Signal {
  std::string name;
  int start_bit = 0;  ///< DBC numbering: Intel = LSB position, Motorola = MSB (sawtooth)
  int length = 1;     ///< bits, 1..64
  ByteOrder byte_order = ByteOrder::kIntel;
  bool is_signed = false;
  ValueType value_type = ValueType::kInteger;
  double factor = 1.0;
  double offset = 0.0;
  double minimum = 0.0;  ///< physical; minimum == maximum (usually 0|0) means "no range"
  double maximum = 0.0;
  std::string unit;
  std::vector<std::string> receivers;
  MuxRole mux = MuxRole::kNone;
  std::uint64_t mux_value = 0;  ///< for kMultiplexed: the multiplexer value selecting this signal
  bool mux_switch_too = false;  ///< "mNM": multiplexed and itself a switch for other signals
  std::string mux_switch;       ///< kMultiplexed: name of the switch signal selecting this one
  std::vector<std::pair<std::uint64_t, std::uint64_t>> mux_ranges;  ///< inclusive raw ranges
  std::map<std::string, std::string> attributes;  ///< every BA_ on this signal, as text
  std::string comment;
  std::map<std::int64_t, std::string> choices;  ///< VAL_ raw value -> label
  int line = 0;                                 ///< where it was defined

  [[nodiscard]] bool has_range() const { return minimum < maximum; }
  [[nodiscard]] bool is_switch() const { return mux == MuxRole::kMultiplexer || mux_switch_too; }
  /// kMultiplexed: true when `switch_raw` falls in one of mux_ranges.
  [[nodiscard]] bool selected_by(std::uint64_t switch_raw) const;
};

struct Message {
  std::uint32_t id = 0;  ///< 11 or 29 bit, without flags
  bool extended = false;
  bool fd = false;  ///< CAN FD message (dlc > 8 or VFrameFormat *CAN_FD)
  std::string name;
  int dlc = 8;  ///< payload bytes, 0..64
  std::string sender;
  std::vector<Signal> signals;
  std::string comment;
  std::optional<double> cycle_time_s;             ///< BA_ "GenMsgCycleTime" (ms in the file)
  std::map<std::string, std::string> attributes;  ///< every BA_ on this message, as text
  int line = 0;

  [[nodiscard]] const Signal* find_signal(const std::string& signal_name) const;
  [[nodiscard]] const Signal* multiplexer() const;  ///< the first "M" signal, nullptr if none
};

struct AttributeDefinition {
  std::string object;  ///< "", "BU_", "BO_", "SG_", "EV_"
  std::string name;
  std::string type;  ///< INT, HEX, FLOAT, STRING, ENUM
  std::vector<std::string> enum_labels;  ///< ENUM only, in index order
  std::string default_value;
};

class Database {
 public:
  std::string source;  ///< file name (or the name given to parse_dbc_string)
  std::string version;
  std::vector<std::string> nodes;
  std::vector<Message> messages;
  std::vector<AttributeDefinition> attribute_definitions;
  std::map<std::string, std::string> value_tables;  ///< VAL_TABLE_ names (contents kept as text)
  std::map<std::string, std::string> attributes;    ///< BA_ on the database itself, as text
  std::map<std::string, std::map<std::string, std::string>> node_attributes;  ///< BA_ BU_
  std::vector<std::string> warnings;                ///< "file:line: reason" for tolerated oddities

  [[nodiscard]] const Message* find(std::uint32_t id, bool extended) const;
  [[nodiscard]] const Message* find(const std::string& message_name) const;

  /// Rebuilds the id/name indexes; build_database() calls it, call it after editing messages.
  void reindex();

 private:
  std::map<std::uint64_t, std::size_t> by_id_;
  std::map<std::string, std::size_t> by_name_;
};

}  // namespace sp::can
