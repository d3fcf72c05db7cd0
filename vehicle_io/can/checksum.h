// The checksum that protects every speedpilot message (assets/can/speedpilot.dbc).
//
// CRC-8 SAE J1850: polynomial 0x1D, initial value 0xFF, no reflection, final XOR 0xFF
// (check value for "123456789" is 0x4B). It runs over the 11/29-bit message id, little endian
// (2 bytes for a standard id, 4 for an extended one), then over the payload bytes 0..dlc-1 with
// the checksum byte itself set to 0. Covering the id catches a frame that arrives under the
// wrong id with an otherwise valid payload.
#pragma once

#include <cstdint>
#include <span>

#include "vehicle_io/can/can_frame.h"

namespace sp::can {

[[nodiscard]] std::uint8_t crc8_sae_j1850(std::span<const std::uint8_t> bytes,
                                          std::uint8_t crc = 0xFF);

/// The speedpilot checksum of `frame`, treating data[checksum_byte] as 0.
[[nodiscard]] std::uint8_t speedpilot_checksum(const CanFrame& frame, int checksum_byte);

}  // namespace sp::can
