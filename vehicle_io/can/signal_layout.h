// Where a signal's bits sit in the payload, in DBC bit numbering (bit b = byte b/8, bit b%8,
// bit 0 the least significant bit of byte 0).
//
// Intel (@1): the start bit is the LSB; bit i of the value is at start + i.
// Motorola (@0): the start bit is the MSB; moving toward the LSB walks down within a byte and
// jumps from bit 8k to bit 8(k+1)+7 (the DBC "sawtooth"), so 7|16@0 covers bytes 0..1 big-endian.
//
// Contract: signal_bit_positions() returns the payload positions from the value's LSB upward,
// or an empty vector when any bit would fall outside the first `payload_bits`.
#pragma once

#include <vector>

#include "vehicle_io/can/dbc_database.h"

namespace sp::can {

[[nodiscard]] std::vector<int> signal_bit_positions(const Signal& s, int payload_bits);

}  // namespace sp::can
