#include "vehicle_io/can/candump_log.h"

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

std::optional<LogEntry> fail(std::string& error, std::string reason) {
  error = std::move(reason);
  return std::nullopt;
}

}  // namespace

std::int64_t stamp_to_us(double stamp_s) {
  return std::isfinite(stamp_s) ? std::llround(stamp_s * 1e6) : 0;
}

std::string format_candump_line(const LogEntry& e) {
  char stamp[48];
  const std::int64_t sec =
      e.stamp_us >= 0 ? e.stamp_us / 1000000 : -((-e.stamp_us + 999999) / 1000000);
  const std::int64_t usec = e.stamp_us - sec * 1000000;
  std::snprintf(stamp, sizeof stamp, "(%010lld.%06lld) ", static_cast<long long>(sec),
                static_cast<long long>(usec));
  return std::string(stamp) + e.interface + " " + to_compact_string(e.frame);
}

std::optional<LogEntry> parse_candump_line(std::string_view line, std::string& error) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  if (line.size() < 2 || line.front() != '(') return fail(error, "expected '(' timestamp");
  const std::size_t close = line.find(')');
  if (close == std::string_view::npos) return fail(error, "missing ')' after timestamp");
  const std::string_view stamp = line.substr(1, close - 1);
  const std::size_t dot = stamp.find('.');
  if (dot == std::string_view::npos || !all_digits(stamp.substr(0, dot)) ||
      stamp.size() - dot - 1 != 6 || !all_digits(stamp.substr(dot + 1)) || dot > 12) {
    return fail(error, "timestamp must be seconds.microseconds (6 digits)");
  }
  LogEntry e;
  e.stamp_us = std::stoll(std::string(stamp.substr(0, dot))) * 1000000 +
               std::stoll(std::string(stamp.substr(dot + 1)));
  std::string_view rest = line.substr(close + 1);
  if (rest.empty() || rest.front() != ' ') return fail(error, "expected ' ' after timestamp");
  rest.remove_prefix(1);
  const std::size_t space = rest.find(' ');
  if (space == std::string_view::npos || space == 0)
    return fail(error, "expected interface and frame");
  e.interface = std::string(rest.substr(0, space));
  std::string_view frame = rest.substr(space + 1);
  const std::size_t hash = frame.find('#');
  if (hash == std::string_view::npos) return fail(error, "frame needs ID#DATA");
  const std::string_view id = frame.substr(0, hash);
  std::string_view data = frame.substr(hash + 1);
  if (!data.empty() && data.front() == '#')
    return fail(error, "CAN FD frames (##) are not supported");
  if (id.size() != 3 && id.size() != 8)
    return fail(error, "id must have 3 (standard) or 8 (extended) hex digits");
  std::uint32_t v = 0;
  for (char c : id) {
    const int h = hex_value(c);
    if (h < 0) return fail(error, "bad hex digit in id");
    v = (v << 4) | static_cast<std::uint32_t>(h);
  }
  if (id.size() == 3) {
    if (v > kStandardIdMask) return fail(error, "standard id exceeds 0x7FF");
    e.frame.id = v;
  } else if (v & 0x20000000u) {
    e.frame.error_frame = true;
    e.frame.id = v & 0x1FFFFFFFu;
  } else {
    if (v > kExtendedIdMask) return fail(error, "extended id exceeds 29 bits");
    e.frame.id = v;
    e.frame.extended = true;
  }
  if (!data.empty() && (data.front() == 'R' || data.front() == 'r')) {
    if (data.size() > 2 || (data.size() == 2 && (data[1] < '0' || data[1] > '8'))) {
      return fail(error, "bad remote frame length");
    }
    e.frame.rtr = true;
    e.frame.dlc = data.size() == 2 ? static_cast<std::uint8_t>(data[1] - '0') : 0;
    return e;
  }
  int nibbles = 0;
  for (char c : data) {
    if (c == '.') continue;
    const int h = hex_value(c);
    if (h < 0) return fail(error, "bad hex digit in data");
    if (nibbles / 2 >= kMaxDlc) return fail(error, "more than 8 data bytes");
    auto& byte = e.frame.data[static_cast<std::size_t>(nibbles / 2)];
    byte = static_cast<std::uint8_t>((byte << 4) | h);
    ++nibbles;
  }
  if (nibbles % 2 != 0) return fail(error, "odd number of hex digits in data");
  e.frame.dlc = static_cast<std::uint8_t>(nibbles / 2);
  return e;
}

void CandumpWriter::write(double stamp_s, const std::string& interface, const CanFrame& frame) {
  write(LogEntry{stamp_to_us(stamp_s), interface, frame});
}

void CandumpWriter::write(const LogEntry& entry) {
  out_ << format_candump_line(entry) << '\n';
  ++lines_;
}

std::vector<LogEntry> read_candump_log(std::istream& in, const std::string& source) {
  std::vector<LogEntry> out;
  std::string line;
  int n = 0;
  std::string error;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto e = parse_candump_line(line, error);
    if (!e) throw CandumpError(source + ":" + std::to_string(n) + ": " + error);
    out.push_back(std::move(*e));
  }
  return out;
}

}  // namespace sp::can
