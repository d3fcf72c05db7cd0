#include "vehicle_io/can/dbc_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "vehicle_io/can/candump_log.h"

namespace sp::can {
namespace {

// Shortest text that reads back as exactly `v` (std::to_chars' round-trip guarantee).
std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string shortest(float v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Digits after the point in the shortest form of v ("0.0625" -> 4; "1e-05" -> 5).
int decimals_of(double v) {
  const std::string s = shortest(std::fabs(v));
  const std::size_t e = s.find('e');
  const std::string mant = s.substr(0, e);
  const std::size_t dot = mant.find('.');
  int d = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  if (e != std::string::npos) d -= std::atoi(s.c_str() + e + 1);
  return std::max(d, 0);
}

std::string num(double v) { return shortest(v); }

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s.append(sep);
    s.append(v[i]);
  }
  return s;
}

std::string hex_id(const Message& m) {
  char buf[16];
  std::snprintf(buf, sizeof buf, m.extended ? "0x%08X" : "0x%03X", static_cast<unsigned>(m.id));
  return buf;
}

std::string mux_text(const Signal& s) {
  if (s.mux == MuxRole::kMultiplexer) return "M";
  if (s.mux != MuxRole::kMultiplexed) return "-";
  std::string t = "m";
  t.append(std::to_string(s.mux_value));
  if (s.mux_switch_too) t.push_back('M');
  const bool simple = s.mux_ranges.size() == 1 && s.mux_ranges[0].first == s.mux_value &&
                      s.mux_ranges[0].second == s.mux_value;
  if (!s.mux_switch.empty()) {
    t += " of " + s.mux_switch;
    if (!simple) {
      std::vector<std::string> r;
      for (const auto& [lo, hi] : s.mux_ranges)
        r.push_back(lo == hi ? std::to_string(lo)
                             : std::to_string(lo).append("-").append(std::to_string(hi)));
      t += " in " + join(r, ",");
    }
  }
  return t;
}

}  // namespace

std::string format_value(const Signal& s, double value) {
  if (s.value_type == ValueType::kFloat32 && s.factor == 1.0 && s.offset == 0.0)
    return shortest(static_cast<float>(value));
  const std::string round_trip = shortest(value);
  if (s.value_type != ValueType::kInteger || !std::isfinite(value)) return round_trip;
  // raw * factor + offset lands on the factor's decimal grid up to rounding noise
  // (3 * 0.1 = 0.30000000000000004): print it on that grid when that is shorter.
  const int decimals = std::min(std::max(decimals_of(s.factor), decimals_of(s.offset)), 17);
  char buf[512];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return round_trip;
  std::string grid(buf, r.ptr);
  if (grid.find('.') != std::string::npos) {
    while (grid.back() == '0') grid.pop_back();
    if (grid.back() == '.') grid.pop_back();
  }
  if (grid == "-0") grid = "0";
  return grid.size() < round_trip.size() ? grid : round_trip;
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
  static const std::vector<std::string> kHeader = {"signal", "start", "len",  "order", "sign",
                                                   "factor", "offset", "range", "unit", "mux",
                                                   "receivers"};
  for (const Message* m : sorted) {
    o << "\n" << hex_id(*m) << " " << m->name << "  dlc " << m->dlc << "  sender " << m->sender;
    if (m->extended) o << "  extended";
    if (m->fd) o << "  CAN FD";
    if (m->cycle_time_s) o << "  cycle " << num(*m->cycle_time_s * 1e3) << " ms";
    o << "\n";
    if (!m->comment.empty()) o << "  comment: " << m->comment << "\n";
    std::vector<std::vector<std::string>> rows{kHeader};
    for (const auto& s : m->signals) {
      const std::string sign = s.value_type == ValueType::kFloat32   ? "float"
                               : s.value_type == ValueType::kFloat64 ? "double"
                               : s.is_signed                         ? "signed"
                                                                     : "unsigned";
      rows.push_back({s.name, std::to_string(s.start_bit), std::to_string(s.length),
                      s.byte_order == ByteOrder::kIntel ? "intel" : "motorola", sign,
                      num(s.factor), num(s.offset),
                      "[" + num(s.minimum) + "|" + num(s.maximum) + "]",
                      s.unit.empty() ? "-" : s.unit, mux_text(s),
                      s.receivers.empty() ? "-" : join(s.receivers, ",")});
    }
    // Columns as wide as their widest cell (names of 40+ characters stay aligned).
    std::vector<std::size_t> width(kHeader.size(), 0);
    for (const auto& r : rows)
      for (std::size_t c = 0; c < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
    for (std::size_t ri = 0; ri < rows.size(); ++ri) {
      std::string line = " ";
      for (std::size_t c = 0; c < rows[ri].size(); ++c) {
        line += " ";
        line += rows[ri][c];
        if (c + 1 < rows[ri].size()) line.append(width[c] - rows[ri][c].size(), ' ');
      }
      o << line << "\n";
      if (ri == 0) continue;
      const Signal& s = m->signals[ri - 1];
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
                          const std::string& source, const DecodeLogOptions& options,
                          const std::function<void(const std::string&)>& on_bad_line) {
  DecodeLogStats stats;
  const CandumpReadStats read = read_candump(
      log, source, {.strict = options.strict},
      [&](const LogEntry& e) {
        ++stats.frames;
        out << format_candump_line(e) << " :: ";
        const Message* m = e.frame.error_frame ? nullptr : db.find(e.frame.id, e.frame.extended);
        if (m == nullptr) {
          ++stats.unknown_id;
          out << (e.frame.error_frame ? "error frame" : "unknown frame id") << "\n";
          return;
        }
        if (e.frame.rtr) {
          ++stats.remote;
          out << m->name << " remote request (dlc " << int{e.frame.dlc} << ")\n";
          return;
        }
        const DecodeResult d = decode_message(*m, e.frame);
        if (d.dlc_mismatch) {
          ++stats.dlc_mismatch;
          out << "[dlc " << int{e.frame.dlc} << " != " << m->dlc << "] ";
        }
        if (e.frame.fd != m->fd) out << (m->fd ? "[classic frame, FD message] " : "[FD frame, classic message] ");
        ++stats.decoded;
        out << format_decoded(*m, d) << "\n";
      },
      on_bad_line);
  stats.bad_lines = read.bad_lines;
  stats.dropped_frames = read.dropped_frames;
  return stats;
}

}  // namespace sp::can
