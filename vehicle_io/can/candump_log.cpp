#include "vehicle_io/can/candump_log.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <istream>
#include <ostream>

namespace sp::can {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

std::int64_t to_int(std::string_view s) {
  std::int64_t v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

std::string quote(char c) {
  if (c >= 0x21 && c <= 0x7E) return std::string("'") + c + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte %u", static_cast<unsigned>(static_cast<unsigned char>(c)));
  return buf;
}

void skip_spaces(std::string_view& s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
}

std::string_view next_token(std::string_view& s) {
  skip_spaces(s);
  std::size_t n = 0;
  while (n < s.size() && s[n] != ' ' && s[n] != '\t') ++n;
  const std::string_view t = s.substr(0, n);
  s.remove_prefix(n);
  return t;
}

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
std::int64_t days_from_civil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const auto yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

// "(sec.frac)" with 6 or 9 fraction digits, or candump -t A's "(YYYY-MM-DD HH:MM:SS.frac)".
bool parse_stamp(std::string_view stamp, LogEntry& e, std::string& error) {
  const std::size_t dot = stamp.rfind('.');
  if (dot == std::string_view::npos) {
    error = "timestamp must be (seconds.microseconds) or (seconds.nanoseconds)";
    return false;
  }
  const std::string_view whole = stamp.substr(0, dot);
  const std::string_view frac = stamp.substr(dot + 1);
  if ((frac.size() != 6 && frac.size() != 9) || !all_digits(frac)) {
    error = "timestamp fraction must have 6 (microseconds) or 9 (nanoseconds) digits";
    return false;
  }
  std::int64_t seconds = 0;
  if (all_digits(whole) && whole.size() <= 12) {
    seconds = to_int(whole);
  } else if (whole.size() == 19 && whole[4] == '-' && whole[7] == '-' && whole[10] == ' ' &&
             whole[13] == ':' && whole[16] == ':' && all_digits(whole.substr(0, 4)) &&
             all_digits(whole.substr(5, 2)) && all_digits(whole.substr(8, 2)) &&
             all_digits(whole.substr(11, 2)) && all_digits(whole.substr(14, 2)) &&
             all_digits(whole.substr(17, 2))) {
    const auto mo = static_cast<unsigned>(to_int(whole.substr(5, 2)));
    const auto d = static_cast<unsigned>(to_int(whole.substr(8, 2)));
    const std::int64_t h = to_int(whole.substr(11, 2));
    const std::int64_t mi = to_int(whole.substr(14, 2));
    const std::int64_t s = to_int(whole.substr(17, 2));
    if (to_int(whole.substr(0, 4)) < 1970 || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 ||
        mi > 59 || s > 60) {
      error = "bad date in timestamp";
      return false;
    }
    seconds = days_from_civil(to_int(whole.substr(0, 4)), mo, d) * 86400 + h * 3600 + mi * 60 + s;
  } else {
    error = "timestamp seconds must be 1..12 digits (or a candump -t A date)";
    return false;
  }
  const std::int64_t f = to_int(frac);
  if (frac.size() == 6) {
    e.stamp_us = seconds * 1000000 + f;
  } else {
    e.stamp_us = seconds * 1000000 + f / 1000;
    e.stamp_sub_us_ns = static_cast<std::uint16_t>(f % 1000);
    e.stamp_ns = true;
  }
  return true;
}

bool parse_id(std::string_view id, CanFrame& f, std::string& error) {
  if (id.size() == 5) {
    error = "CAN XL frames (5-digit priority/VCID) are not supported";
    return false;
  }
  if (id.size() != 3 && id.size() != 8) {
    error = "id must have 3 (standard) or 8 (extended) hex digits, got " +
            std::to_string(id.size());
    return false;
  }
  std::uint32_t v = 0;
  for (char c : id) {
    const int h = hex_value(c);
    if (h < 0) {
      error = "bad hex digit " + quote(c) + " in id";
      return false;
    }
    v = (v << 4) | static_cast<std::uint32_t>(h);
  }
  if (id.size() == 3) {
    if (v > kStandardIdMask) {
      error = "standard id exceeds 0x7FF";
      return false;
    }
    f.id = v;
  } else if (v & 0x20000000u) {
    f.error_frame = true;
    f.id = v & kExtendedIdMask;
  } else {
    if (v > kExtendedIdMask) {
      error = "extended id exceeds 29 bits";
      return false;
    }
    f.id = v;
    f.extended = true;
  }
  return true;
}

// "_X" after an 8-byte classic payload or R8: the raw DLC 9..F.
bool parse_raw_dlc(std::string_view s, CanFrame& f, std::string& error) {
  if (s.empty()) return true;
  if (s.size() != 2 || s[0] != '_') {
    error = "unexpected " + quote(s[0]) + " after the data";
    return false;
  }
  const int d = hex_value(s[1]);
  if (f.dlc != kMaxDlc || d < 9) {
    error = "raw dlc suffix _X needs 8 data bytes (R8) and X in 9..F";
    return false;
  }
  f.len8_dlc = static_cast<std::uint8_t>(d);
  return true;
}

// The compact "ID#DATA" form (lib.c parse_canframe).
bool parse_compact(std::string_view frame, CanFrame& f, std::string& error) {
  const std::size_t hash = frame.find('#');
  if (hash == std::string_view::npos) {
    error = "frame needs ID#DATA";
    return false;
  }
  if (!parse_id(frame.substr(0, hash), f, error)) return false;
  std::string_view data = frame.substr(hash + 1);
  if (!data.empty() && (data.front() == 'R' || data.front() == 'r')) {
    if (f.error_frame) {
      error = "an error frame cannot be a remote frame";
      return false;
    }
    data.remove_prefix(1);
    f.rtr = true;
    if (!data.empty() && data.front() != '_') {
      const int d = hex_value(data.front());
      if (d < 0 || d > kMaxDlc) {
        error = "bad remote frame length " + quote(data.front()) + " (R0..R8)";
        return false;
      }
      f.dlc = static_cast<std::uint8_t>(d);
      data.remove_prefix(1);
    }
    return parse_raw_dlc(data, f, error);
  }
  std::size_t max_len = kMaxDlc;
  if (!data.empty() && data.front() == '#') {
    if (data.size() < 2 || hex_value(data[1]) < 0) {
      error = "CAN FD frame needs a flags nibble after ## (e.g. 123##1AABB)";
      return false;
    }
    f.fd = true;
    f.fd_flags = static_cast<std::uint8_t>(hex_value(data[1]));
    data.remove_prefix(2);
    max_len = kMaxFdLen;
  }
  std::size_t n = 0;
  while (!data.empty() && data.front() != '_') {
    if (data.front() == '.') {
      data.remove_prefix(1);
      continue;
    }
    const int hi = hex_value(data.front());
    if (hi < 0) {
      error = "bad hex digit " + quote(data.front()) + " in data";
      return false;
    }
    if (data.size() < 2 || data[1] == '.' || data[1] == '_') {
      error = "odd number of hex digits in data";
      return false;
    }
    const int lo = hex_value(data[1]);
    if (lo < 0) {
      error = "bad hex digit " + quote(data[1]) + " in data";
      return false;
    }
    if (n >= max_len) {
      error = f.fd ? "more than 64 data bytes in a CAN FD frame"
                   : "more than 8 data bytes in a classic frame (CAN FD frames are ID##F...)";
      return false;
    }
    f.data[n++] = static_cast<std::uint8_t>((hi << 4) | lo);
    data.remove_prefix(2);
  }
  f.dlc = static_cast<std::uint8_t>(n);
  if (!data.empty() && f.fd) {
    error = "raw dlc suffix _X is for classic frames only";
    return false;
  }
  return parse_raw_dlc(data, f, error);
}

// The plain candump line after stamp and interface: [RX|TX F F] ID [len] data [ascii|ERRORFRAME]
bool parse_plain(std::string_view rest, CanFrame& f, char& direction, std::string& error) {
  std::string_view t = next_token(rest);
  if (t == "RX" || t == "TX") {
    direction = t[0] == 'R' ? 'R' : 'T';
    const std::string_view brs = next_token(rest);
    const std::string_view esi = next_token(rest);
    if ((brs != "-" && brs != "B") || (esi != "-" && esi != "E")) {
      error = "candump -x flags must be '- -', 'B -', '- E' or 'B E'";
      return false;
    }
    f.fd_flags = static_cast<std::uint8_t>((brs == "B" ? kFdFlagBrs : 0) | (esi == "E" ? kFdFlagEsi : 0));
    t = next_token(rest);
  }
  if (!parse_id(t, f, error)) return false;
  const std::string_view len = next_token(rest);
  int n = -1;
  if (len.size() == 3 && len[0] == '[' && len[2] == ']' && len[1] >= '0' && len[1] <= '8') {
    n = len[1] - '0';
  } else if (len.size() == 4 && len[0] == '[' && len[3] == ']' && all_digits(len.substr(1, 2))) {
    n = static_cast<int>(to_int(len.substr(1, 2)));  // two digits: CAN FD
    if (n > kMaxFdLen) {
      error = "CAN FD length exceeds 64";
      return false;
    }
    f.fd = true;
  } else if (len.size() == 3 && len[0] == '{' && len[2] == '}' && hex_value(len[1]) >= 0) {
    const int d = hex_value(len[1]);
    n = d > kMaxDlc ? kMaxDlc : d;
    if (d > kMaxDlc) f.len8_dlc = static_cast<std::uint8_t>(d);
  } else {
    error = "expected the length [N] after the id (candump's plain output), got '" +
            std::string(len.substr(0, 16)) + "'";
    return false;
  }
  if (!f.fd && f.fd_flags != 0) {
    error = "FD flags (B/E) on a classic frame";
    return false;
  }
  f.dlc = static_cast<std::uint8_t>(n);
  skip_spaces(rest);
  if (rest.substr(0, 14) == "remote request") {
    if (f.fd || f.error_frame) {
      error = "a CAN FD or error frame cannot be a remote frame";
      return false;
    }
    f.rtr = true;
    rest.remove_prefix(14);
    skip_spaces(rest);
    if (!rest.empty()) {
      error = "unexpected text after 'remote request'";
      return false;
    }
    return true;
  }
  for (int i = 0; i < n; ++i) {
    const std::string_view b = next_token(rest);
    unsigned v = 0;
    bool ok = false;
    if (b.size() == 2 && hex_value(b[0]) >= 0 && hex_value(b[1]) >= 0) {
      v = static_cast<unsigned>(hex_value(b[0]) * 16 + hex_value(b[1]));
      ok = true;
    } else if (b.size() == 8 && b.find_first_not_of("01") == std::string_view::npos) {
      for (char c : b) v = (v << 1) | static_cast<unsigned>(c - '0');  // candump -b
      ok = true;
    }
    if (!ok) {
      error = "expected " + std::to_string(n) + " data bytes, byte " + std::to_string(i + 1) +
              " is '" + std::string(b.substr(0, 16)) + "'";
      return false;
    }
    f.data[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v);
  }
  skip_spaces(rest);
  if (rest.empty() || rest.front() == '\'') return true;  // -a's ASCII column
  if (rest == "ERRORFRAME" && f.error_frame) return true;
  error = "unexpected text after the data: '" + std::string(rest.substr(0, 16)) + "'";
  return false;
}

std::optional<LogEntry> fail(std::string& error, std::string reason) {
  error = std::move(reason);
  return std::nullopt;
}

}  // namespace

std::int64_t stamp_to_us(double stamp_s) {
  return std::isfinite(stamp_s) ? std::llround(stamp_s * 1e6) : 0;
}

std::string format_candump_line(const LogEntry& e) {
  char stamp[64];
  const std::int64_t sec =
      e.stamp_us >= 0 ? e.stamp_us / 1000000 : -((-e.stamp_us + 999999) / 1000000);
  const std::int64_t usec = e.stamp_us - sec * 1000000;
  if (e.stamp_ns) {
    std::snprintf(stamp, sizeof stamp, "(%010lld.%06lld%03u) ", static_cast<long long>(sec),
                  static_cast<long long>(usec), static_cast<unsigned>(e.stamp_sub_us_ns % 1000));
  } else {
    std::snprintf(stamp, sizeof stamp, "(%010lld.%06lld) ", static_cast<long long>(sec),
                  static_cast<long long>(usec));
  }
  std::string s = std::string(stamp) + e.interface + " " + to_compact_string(e.frame);
  if (e.direction == 'R' || e.direction == 'T') {
    s.push_back(' ');
    s.push_back(e.direction);
  }
  return s;
}

std::optional<LogEntry> parse_candump_line(std::string_view line, std::string& error) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
    line.remove_suffix(1);
  LogEntry e;
  std::string_view rest = line;
  skip_spaces(rest);
  bool stamped = false;
  if (!rest.empty() && rest.front() == '(') {
    const std::size_t close = rest.find(')');
    if (close == std::string_view::npos) return fail(error, "missing ')' after timestamp");
    if (!parse_stamp(rest.substr(1, close - 1), e, error)) return std::nullopt;
    rest.remove_prefix(close + 1);
    stamped = true;
    if (rest.empty() || (rest.front() != ' ' && rest.front() != '\t'))
      return fail(error, "expected ' ' after timestamp");
  }
  const std::string_view iface = next_token(rest);
  if (iface.empty()) return fail(error, "expected interface and frame");
  if (iface.size() > 64) return fail(error, "interface name longer than 64 bytes");
  if (iface.find('#') != std::string_view::npos)
    return fail(error, "expected '(' timestamp, then interface and ID#DATA (candump -l format)");
  e.interface = std::string(iface);
  skip_spaces(rest);
  if (rest.empty()) return fail(error, "expected interface and frame");
  const std::string_view first = rest.substr(0, rest.find_first_of(" \t"));
  if (first.find('#') != std::string_view::npos) {  // the log format
    if (!stamped) return fail(error, "expected '(' timestamp before the interface (candump -l format)");
    std::string_view frame = next_token(rest);
    if (!parse_compact(frame, e.frame, error)) return std::nullopt;
    const std::string_view dir = next_token(rest);
    if (dir == "R" || dir == "T") {
      e.direction = dir[0];
    } else if (!dir.empty()) {
      return fail(error, "unexpected '" + std::string(dir.substr(0, 16)) +
                             "' after the frame (candump -x writes R or T)");
    }
    skip_spaces(rest);
    if (!rest.empty()) return fail(error, "unexpected text after the frame");
    return e;
  }
  if (rest.find('#') != std::string_view::npos)
    return fail(error, "expected '(' timestamp, interface and ID#DATA (candump -l format)");
  std::string plain_error;
  if (!parse_plain(rest, e.frame, e.direction, plain_error)) {
    return fail(error, plain_error +
                           " (lines are candump -l's '(sec.usec) iface ID#DATA' or candump's "
                           "plain 'iface ID [len] data')");
  }
  return e;
}

void CandumpWriter::write(double stamp_s, const std::string& interface, const CanFrame& frame) {
  write(LogEntry{stamp_to_us(stamp_s), interface, frame});
}

void CandumpWriter::write(const LogEntry& entry) {
  out_ << format_candump_line(entry) << '\n';
  ++lines_;
}

namespace {

// One line into `line` (at most kMaxCandumpLineBytes kept); false at the end of input.
bool read_line(std::streambuf& sb, std::string& line, bool& too_long) {
  line.clear();
  too_long = false;
  bool any = false;
  for (int c = sb.sbumpc(); c != std::char_traits<char>::eof(); c = sb.sbumpc()) {
    any = true;
    if (c == '\n') return true;
    if (line.size() < kMaxCandumpLineBytes)
      line.push_back(static_cast<char>(c));
    else
      too_long = true;
  }
  return any;
}

// "DROPCOUNT: dropped 3 CAN frames on 'can0' socket (total drops 3)" -> 3
std::uint64_t dropped_count(std::string_view line) {
  const std::size_t at = line.find("dropped ");
  if (at == std::string_view::npos) return 0;
  std::uint64_t v = 0;
  const std::string_view n = line.substr(at + 8);
  std::from_chars(n.data(), n.data() + n.size(), v);
  return v;
}

}  // namespace

CandumpReadStats read_candump(std::istream& in, const std::string& source,
                              const CandumpReadOptions& options,
                              const std::function<void(const LogEntry&)>& on_frame,
                              const std::function<void(const std::string&)>& on_bad_line) {
  CandumpReadStats stats;
  std::streambuf* sb = in.rdbuf();
  if (sb == nullptr) return stats;
  std::string line;
  line.reserve(256);
  std::string error;
  bool too_long = false;
  while (read_line(*sb, line, too_long)) {
    ++stats.lines;
    auto bad = [&](const std::string& reason) {
      ++stats.bad_lines;
      const std::string text = source + ":" + std::to_string(stats.lines) + ": " + reason;
      if (options.strict) throw CandumpError(text);
      if (on_bad_line) on_bad_line(text);
    };
    if (too_long) {
      bad("line longer than " + std::to_string(kMaxCandumpLineBytes) + " bytes");
      continue;
    }
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line.front() == '\t') continue;  // candump -e: error frame details under the frame
    if (line.rfind("DROPCOUNT:", 0) == 0) {
      ++stats.dropcount_lines;
      stats.dropped_frames += dropped_count(line);
      continue;
    }
    auto e = parse_candump_line(line, error);
    if (!e) {
      bad(error);
      continue;
    }
    ++stats.frames;
    on_frame(*e);
  }
  return stats;
}

std::vector<LogEntry> read_candump_log(std::istream& in, const std::string& source) {
  std::vector<LogEntry> out;
  (void)read_candump(in, source, {.strict = true},
                     [&](const LogEntry& e) { out.push_back(e); });
  return out;
}

}  // namespace sp::can
