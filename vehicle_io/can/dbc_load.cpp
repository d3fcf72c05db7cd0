#include "vehicle_io/can/dbc_load.h"

#include <charconv>
#include <fstream>
#include <sstream>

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
  for (const auto& a : doc.attribute_values) {
    if (a.target.object != "BO_") continue;
    if (Message* m = find_message(db.messages, a.target.id, a.target.extended))
      m->attributes[a.name] = a.value;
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

Database parse_dbc_string(std::string_view text, const std::string& source,
                          const DbcValidateOptions& options) {
  DbcDocument doc = parse_dbc(text, source);
  std::vector<std::string> warnings = validate_dbc(doc, options);
  return build_database(std::move(doc), std::move(warnings));
}

Database load_dbc_file(const std::string& path, const DbcValidateOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DbcError(path, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_dbc_string(text.str(), path, options);
}

}  // namespace sp::can
