#include "vehicle_io/can/dbc_load.h"

#include <charconv>
#include <fstream>
#include <map>
#include <set>

#include "vehicle_io/can/dbc_error.h"

namespace sp::can {
namespace {

Message* find_message(std::vector<Message>& messages, std::uint32_t id, bool extended) {
  for (auto& m : messages) {
    if (m.id == id && m.extended == extended) return &m;
  }
  return nullptr;
}

Signal* find_signal(std::vector<Message>& messages, std::uint32_t id, bool extended,
                    const std::string& name) {
  Message* m = find_message(messages, id, extended);
  if (m == nullptr) return nullptr;
  for (auto& s : m->signals) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::optional<double> to_double(const std::string& text) {
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace

const Signal* Message::find_signal(const std::string& signal_name) const {
  for (const auto& s : signals) {
    if (s.name == signal_name) return &s;
  }
  return nullptr;
}

const Signal* Message::multiplexer() const {
  for (const auto& s : signals) {
    if (s.mux == MuxRole::kMultiplexer) return &s;
  }
  return nullptr;
}

const Message* Database::find(std::uint32_t id, bool extended) const {
  const auto it = by_id_.find((static_cast<std::uint64_t>(extended) << 32) | id);
  return it == by_id_.end() ? nullptr : &messages[it->second];
}

const Message* Database::find(const std::string& message_name) const {
  const auto it = by_name_.find(message_name);
  return it == by_name_.end() ? nullptr : &messages[it->second];
}

void Database::reindex() {
  by_id_.clear();
  by_name_.clear();
  for (std::size_t i = 0; i < messages.size(); ++i) {
    by_id_[(static_cast<std::uint64_t>(messages[i].extended) << 32) | messages[i].id] = i;
    by_name_[messages[i].name] = i;
  }
}

Database build_database(DbcDocument doc, std::vector<std::string> warnings) {
  Database db;
  db.source = doc.source;
  db.version = doc.version;
  db.nodes = std::move(doc.nodes);
  db.messages = std::move(doc.messages);
  db.attribute_definitions = std::move(doc.attribute_definitions);
  db.value_tables = std::move(doc.value_tables);
  db.warnings = std::move(warnings);
  for (const auto& c : doc.comments) {
    if (c.target.object == "BO_") {
      if (Message* m = find_message(db.messages, c.target.id, c.target.extended))
        m->comment = c.text;
    } else if (c.target.object == "SG_") {
      if (Signal* s = find_signal(db.messages, c.target.id, c.target.extended, c.target.name))
        s->comment = c.text;
    }
  }
  for (const auto& c : doc.choices) {
    if (Signal* s = find_signal(db.messages, c.id, c.extended, c.signal)) s->choices = c.labels;
  }
  for (const auto& v : doc.value_types) {
    if (Signal* s = find_signal(db.messages, v.id, v.extended, v.signal)) {
      s->value_type = v.type == 1   ? ValueType::kFloat32
                      : v.type == 2 ? ValueType::kFloat64
                                    : ValueType::kInteger;
    }
  }
  for (auto& m : db.messages) {
    for (auto& s : m.signals) {
      if (s.mux != MuxRole::kMultiplexed) continue;
      DbcMuxResolution r = resolve_mux(doc, m, s);
      s.mux_switch = std::move(r.switch_name);
      s.mux_ranges = std::move(r.ranges);
    }
  }
  for (const auto& a : doc.attribute_values) {
    if (a.target.object == "BO_") {
      if (Message* m = find_message(db.messages, a.target.id, a.target.extended))
        m->attributes[a.name] = a.value;
    } else if (a.target.object == "SG_") {
      if (Signal* s = find_signal(db.messages, a.target.id, a.target.extended, a.target.name))
        s->attributes[a.name] = a.value;
    } else if (a.target.object == "BU_") {
      db.node_attributes[a.target.name][a.name] = a.value;
    } else if (a.target.object.empty()) {
      db.attributes[a.name] = a.value;
    }
  }
  // VFrameFormat (CANdb++): an ENUM whose labels say which frames are CAN FD.
  const AttributeDefinition* frame_format = nullptr;
  for (const auto& d : db.attribute_definitions) {
    if (d.name == "VFrameFormat") frame_format = &d;
  }
  auto names_fd = [&](const std::string& value) {
    if (frame_format == nullptr) return false;
    std::string label = value;
    if (frame_format->type == "ENUM") {
      const std::optional<double> index = to_double(value);
      if (!index || *index < 0 || *index >= static_cast<double>(frame_format->enum_labels.size()))
        return false;
      label = frame_format->enum_labels[static_cast<std::size_t>(*index)];
    }
    return label.find("FD") != std::string::npos;
  };
  for (auto& m : db.messages) {
    const auto it = m.attributes.find("VFrameFormat");
    const bool by_attribute = it != m.attributes.end()
                                  ? names_fd(it->second)
                                  : (frame_format != nullptr && names_fd(frame_format->default_value));
    m.fd = m.dlc > 8 || by_attribute;
  }
  std::optional<double> default_cycle_ms;
  for (const auto& d : db.attribute_definitions) {
    if (d.name == "GenMsgCycleTime") default_cycle_ms = to_double(d.default_value);
  }
  for (auto& m : db.messages) {
    const auto it = m.attributes.find("GenMsgCycleTime");
    const std::optional<double> ms =
        it != m.attributes.end() ? to_double(it->second) : default_cycle_ms;
    if (ms && *ms > 0.0) m.cycle_time_s = *ms * 1e-3;
  }
  db.reindex();
  return db;
}

namespace {

template <typename T>
void erase_indexes(std::vector<T>& v, std::set<std::size_t> drop) {
  std::size_t w = 0;
  for (std::size_t r = 0; r < v.size(); ++r) {
    if (!drop.contains(r)) {
      if (w != r) v[w] = std::move(v[r]);
      ++w;
    }
  }
  v.resize(w);
}

// Lenient load: every error becomes a warning and what it names is dropped; repeated because
// dropping a signal can leave another finding (a multiplexed signal whose switch went).
void drop_errors(DbcDocument& doc, const DbcValidateOptions& options) {
  for (auto& e : doc.errors) doc.warnings.push_back({e.line, e.reason + " (skipped)"});
  doc.errors.clear();
  for (int pass = 0; pass < 8; ++pass) {
    DbcValidation v = check_dbc(doc, options);
    if (v.errors.empty()) return;
    std::set<std::size_t> messages, value_types, mux_entries;
    std::map<std::size_t, std::set<std::size_t>> signals;
    for (auto& e : v.errors) {
      std::string what = " (skipped)";
      if (e.mux_entry != kNoIndex) mux_entries.insert(e.mux_entry);
      if (e.value_type != kNoIndex) {
        value_types.insert(e.value_type);
        what = " (SIG_VALTYPE_ skipped)";
      } else if (e.message != kNoIndex && e.signal != kNoIndex) {
        signals[e.message].insert(e.signal);
        what = " (signal skipped)";
      } else if (e.message != kNoIndex) {
        messages.insert(e.message);
        what = " (message skipped)";
      }
      doc.warnings.push_back({e.line, e.reason + what});
    }
    for (auto& [mi, sis] : signals) erase_indexes(doc.messages[mi].signals, sis);
    erase_indexes(doc.messages, messages);
    erase_indexes(doc.value_types, value_types);
    erase_indexes(doc.mux_values, mux_entries);
  }
  // Not reached with the findings check_dbc() makes (each names something to drop); kept so
  // a future finding without a target cannot turn into a silent load.
  validate_dbc(doc, {.strict = false, .lenient = true});
}

}  // namespace

Database parse_dbc_string(std::string_view text, const std::string& source,
                          const DbcValidateOptions& options) {
  DbcDocument doc = parse_dbc(text, source);
  if (options.lenient) drop_errors(doc, options);
  std::vector<std::string> warnings = validate_dbc(doc, options);
  return build_database(std::move(doc), std::move(warnings));
}

Database load_dbc_file(const std::string& path, const DbcValidateOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DbcError(path, 0, "cannot open file");
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {  // bounded: /dev/zero cannot fill memory
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxDbcBytes) {
      throw DbcError(path, 0,
                     "file exceeds the " + std::to_string(kMaxDbcBytes >> 20) +
                         " MiB limit for a DBC file");
    }
  }
  return parse_dbc_string(text, path, options);
}

}  // namespace sp::can
