#include "vehicle_io/can/can_frame.h"

#include <cstdio>

namespace sp::can {

std::string to_compact_string(const CanFrame& f) {
  char buf[32];
  std::string s;
  if (f.error_frame || f.extended) {
    std::snprintf(buf, sizeof buf, "%08X#",
                  static_cast<unsigned>(f.id | (f.error_frame ? 0x20000000u : 0u)));
  } else {
    std::snprintf(buf, sizeof buf, "%03X#", static_cast<unsigned>(f.id));
  }
  s = buf;
  if (f.rtr) return s + "R";
  for (int i = 0; i < std::min<int>(f.dlc, kMaxDlc); ++i) {
    std::snprintf(buf, sizeof buf, "%02X",
                  static_cast<unsigned>(f.data[static_cast<std::size_t>(i)]));
    s += buf;
  }
  return s;
}

}  // namespace sp::can
