#include "vehicle_io/can/signal_layout.h"

namespace sp::can {

std::vector<int> signal_bit_positions(const Signal& s, int payload_bits) {
  std::vector<int> lsb_first(static_cast<std::size_t>(s.length));
  if (s.byte_order == ByteOrder::kIntel) {
    for (int i = 0; i < s.length; ++i) {
      const int pos = s.start_bit + i;
      if (pos >= payload_bits) return {};
      lsb_first[static_cast<std::size_t>(i)] = pos;
    }
    return lsb_first;
  }
  int pos = s.start_bit;  // MSB first, then toward the LSB
  for (int i = s.length - 1; i >= 0; --i) {
    if (pos < 0 || pos >= payload_bits) return {};
    lsb_first[static_cast<std::size_t>(i)] = pos;
    pos = (pos % 8 == 0) ? pos + 15 : pos - 1;
  }
  return lsb_first;
}

}  // namespace sp::can
