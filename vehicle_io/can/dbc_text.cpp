#include "vehicle_io/can/dbc_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "vehicle_io/can/candump_log.h"

namespace sp::can {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s.append(sep);
    s.append(v[i]);
  }
  return s;
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

std::string range_text(const Signal& s) {
  std::string r = "[";
  r.append(num(s.minimum)).append("|").append(num(s.maximum)).append("]");
  return r;
}

std::string hex_id(const Message& m) {
  char buf[16];
  std::snprintf(buf, sizeof buf, m.extended ? "0x%08X" : "0x%03X", static_cast<unsigned>(m.id));
  return buf;
}

}  // namespace

std::string format_value(const Signal& s, double value) {
  int decimals = 0;
  if (s.value_type != ValueType::kInteger) {
    decimals = 6;
  } else if (std::fabs(s.factor) < 1.0 || std::fmod(s.offset, 1.0) != 0.0) {
    const double step = std::fabs(s.factor) < 1.0 ? std::fabs(s.factor) : 1.0;
    decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 9);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

std::string dump_dbc(const Database& db) {
  std::ostringstream o;
  std::vector<const Message*> sorted;
  for (const auto& m : db.messages) sorted.push_back(&m);
  std::sort(sorted.begin(), sorted.end(), [](const Message* a, const Message* b) {
    return std::pair(a->extended, a->id) < std::pair(b->extended, b->id);
  });
  o << "DBC " << db.source << ": " << db.messages.size() << " messages, version \"" << db.version
    << "\"\n";
  if (!db.nodes.empty()) o << "Nodes: " << join(db.nodes, " ") << "\n";
  for (const Message* m : sorted) {
    o << "\n" << hex_id(*m) << " " << m->name << "  dlc " << m->dlc << "  sender " << m->sender;
    if (m->extended) o << "  extended";
    if (m->cycle_time_s) o << "  cycle " << num(*m->cycle_time_s * 1e3) << " ms";
    o << "\n";
    if (!m->comment.empty()) o << "  comment: " << m->comment << "\n";
    o << "  " << pad("signal", 28) << pad("start", 6) << pad("len", 4) << pad("order", 9)
      << pad("sign", 9) << pad("factor", 10) << pad("offset", 10) << pad("range", 22)
      << pad("unit", 12) << pad("mux", 6) << "receivers\n";
    for (const auto& s : m->signals) {
      std::string mux = "-";
      if (s.mux == MuxRole::kMultiplexer) mux = "M";
      if (s.mux == MuxRole::kMultiplexed)
        mux = std::string(1, 'm').append(std::to_string(s.mux_value));
      std::string sign = s.value_type == ValueType::kFloat32   ? "float"
                         : s.value_type == ValueType::kFloat64 ? "double"
                         : s.is_signed                         ? "signed"
                                                               : "unsigned";
      o << "  " << pad(s.name, 28) << pad(std::to_string(s.start_bit), 6)
        << pad(std::to_string(s.length), 4)
        << pad(s.byte_order == ByteOrder::kIntel ? "intel" : "motorola", 9) << pad(sign, 9)
        << pad(num(s.factor), 10) << pad(num(s.offset), 10) << pad(range_text(s), 22)
        << pad(s.unit.empty() ? "-" : s.unit, 12) << pad(mux, 6)
        << (s.receivers.empty() ? "-" : join(s.receivers, ",")) << "\n";
      if (!s.choices.empty()) {
        std::vector<std::string> labels;
        for (const auto& [v, l] : s.choices) labels.push_back(std::to_string(v) + "=" + l);
        o << "    values: " << join(labels, ", ") << "\n";
      }
    }
  }
  return o.str();
}

std::string format_decoded(const Message& m, const DecodeResult& decoded) {
  std::vector<std::string> parts;
  for (const auto& d : decoded.signals) {
    const auto label = d.signal->choices.find(d.raw);
    std::string text = d.signal->name + ": ";
    if (label != d.signal->choices.end()) {
      text += label->second;
    } else {
      text += format_value(*d.signal, d.value);
      if (!d.signal->unit.empty()) text += " " + d.signal->unit;
    }
    parts.push_back(std::move(text));
  }
  return m.name + "(" + join(parts, ", ") + ")";
}

DecodeLogStats decode_log(const Database& db, std::istream& log, std::ostream& out,
                          const std::string& source) {
  DecodeLogStats stats;
  for (const LogEntry& e : read_candump_log(log, source)) {
    ++stats.frames;
    out << format_candump_line(e) << " :: ";
    const Message* m = e.frame.error_frame ? nullptr : db.find(e.frame.id, e.frame.extended);
    if (m == nullptr) {
      ++stats.unknown_id;
      out << (e.frame.error_frame ? "error frame" : "unknown frame id") << "\n";
      continue;
    }
    const DecodeResult d = decode_message(*m, e.frame);
    if (d.dlc_mismatch) {
      ++stats.dlc_mismatch;
      out << "[dlc " << int{e.frame.dlc} << " != " << m->dlc << "] ";
    }
    ++stats.decoded;
    out << format_decoded(*m, d) << "\n";
  }
  return stats;
}

}  // namespace sp::can
