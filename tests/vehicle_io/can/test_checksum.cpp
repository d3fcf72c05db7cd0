// CRC-8 SAE J1850 against its published check value, and the speedpilot checksum's coverage
// of id and payload (checksum byte excluded).
#include <gtest/gtest.h>

#include <string_view>

#include "vehicle_io/can/checksum.h"

namespace sp::can {
namespace {

TEST(CanChecksum, Crc8SaeJ1850CheckValue) {
  constexpr std::string_view kCheck = "123456789";
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(kCheck.data());
  EXPECT_EQ(crc8_sae_j1850({bytes, kCheck.size()}), 0x4B);
  EXPECT_EQ(crc8_sae_j1850({}), 0x00);  // init 0xFF xor out 0xFF
}

TEST(CanChecksum, CoversIdAndPayloadButNotTheChecksumByte) {
  CanFrame f;
  f.id = 0x0A0;
  f.dlc = 4;
  f.data = {0x10, 0x20, 0x30, 0x00};
  const std::uint8_t c = speedpilot_checksum(f, 3);
  CanFrame with_checksum = f;
  with_checksum.data[3] = c;
  EXPECT_EQ(speedpilot_checksum(with_checksum, 3), c);
  CanFrame other_id = f;
  other_id.id = 0x0A1;
  EXPECT_NE(speedpilot_checksum(other_id, 3), c);
  for (int byte = 0; byte < 3; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      CanFrame flipped = f;
      flipped.data[static_cast<std::size_t>(byte)] ^= static_cast<std::uint8_t>(1u << bit);
      EXPECT_NE(speedpilot_checksum(flipped, 3), c) << "byte " << byte << " bit " << bit;
    }
  }
  // Known value, pinned so that the car side can be implemented from docs/can.md alone:
  // CRC over {A0 00 10 20 30 00}.
  const std::uint8_t expect =
      crc8_sae_j1850(std::array<std::uint8_t, 6>{0xA0, 0x00, 0x10, 0x20, 0x30, 0x00});
  EXPECT_EQ(c, expect);
}

}  // namespace
}  // namespace sp::can
