#include "vehicle_io/can/can_frame.h"

#include <algorithm>

namespace sp::can {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

void put_hex(std::string& s, std::uint32_t v, int digits) {
  for (int i = digits - 1; i >= 0; --i) s.push_back(kHex[(v >> (4 * i)) & 0xFu]);
}

}  // namespace

std::string to_compact_string(const CanFrame& f) {
  std::string s;
  s.reserve(16 + 2 * static_cast<std::size_t>(f.dlc));
  if (f.error_frame || f.extended) {
    put_hex(s, f.id | (f.error_frame ? 0x20000000u : 0u), 8);
  } else {
    put_hex(s, f.id, 3);
  }
  s.push_back('#');
  const int len = std::min<int>(f.dlc, f.fd ? kMaxFdLen : kMaxDlc);
  const bool raw_dlc = !f.fd && len == kMaxDlc && f.len8_dlc > kMaxDlc && f.len8_dlc <= 15;
  if (!f.fd && f.rtr) {
    s.push_back('R');
    if (len > 0) s.push_back(kHex[len]);
    if (raw_dlc) {
      s.push_back('_');
      s.push_back(kHex[f.len8_dlc]);
    }
    return s;
  }
  if (f.fd) {
    s.push_back('#');
    s.push_back(kHex[f.fd_flags & 0xFu]);
  }
  for (int i = 0; i < len; ++i) put_hex(s, f.data[static_cast<std::size_t>(i)], 2);
  if (raw_dlc) {
    s.push_back('_');
    s.push_back(kHex[f.len8_dlc]);
  }
  return s;
}

}  // namespace sp::can
