#include "vehicle_io/can/checksum.h"

#include <array>

namespace sp::can {
namespace {

constexpr std::uint8_t kPoly = 0x1D;

// Unfinished CRC (no final XOR) so that several spans can be chained.
std::uint8_t crc8_update(std::span<const std::uint8_t> bytes, std::uint8_t crc) {
  for (std::uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x80u) ? static_cast<std::uint8_t>((crc << 1) ^ kPoly)
                          : static_cast<std::uint8_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace

std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> bytes, std::uint8_t crc) {
  return static_cast<std::uint8_t>(crc8_update(bytes, crc) ^ 0xFFu);
}

std::uint8_t speedpilot_checksum(const CanFrame& frame, int checksum_byte) {
  std::array<std::uint8_t, 4 + kMaxDlc> buf{};
  std::size_t n = 0;
  const int id_bytes = frame.extended ? 4 : 2;
  for (int i = 0; i < id_bytes; ++i) buf[n++] = static_cast<std::uint8_t>(frame.id >> (8 * i));
  const int dlc = std::min<int>(frame.dlc, kMaxDlc);
  for (int i = 0; i < dlc; ++i)
    buf[n++] = i == checksum_byte ? std::uint8_t{0} : frame.data[static_cast<std::size_t>(i)];
  return crc8_sae_j1850(std::span<const std::uint8_t>(buf.data(), n));
}

}  // namespace sp::can
