// Frame <-> signal values for DBC messages: raw bit fields (Intel and Motorola, see
// signal_layout.h), two's-complement signs, IEEE float signals, and the physical scaling
// physical = raw * factor + offset.
//
// Decoding never throws: a frame shorter than the message reports dlc_mismatch and decodes only
// the signals that fit; a remote frame (rtr) decodes no signal. Payloads are up to 64 bytes (CAN
// FD). Multiplexed messages decode a signal only when its switch is present and selects it
// (simple mN, or extended multiplexing's SG_MUL_VAL_ ranges and switch chains). Encoding clamps each physical value to [min, max] (when the DBC
// gives a range) and to what the raw field can hold, and lists what it clamped; a non-finite
// value, an unknown signal name, or a signal of another multiplexer value is an error result.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vehicle_io/can/can_frame.h"
#include "vehicle_io/can/dbc_database.h"

namespace sp::can {

struct DecodedSignal {
  const Signal* signal = nullptr;
  double value = 0.0;    ///< physical
  std::int64_t raw = 0;  ///< sign-extended raw value (the VAL_ key)
};

struct DecodeResult {
  std::vector<DecodedSignal> signals;
  bool dlc_mismatch = false;  ///< frame.dlc != message dlc
  [[nodiscard]] const DecodedSignal* find(const std::string& name) const;
};

struct EncodeResult {
  CanFrame frame;
  std::vector<std::string> clamped;  ///< names of signals whose value was clamped
  std::string error;                 ///< empty on success
  [[nodiscard]] bool ok() const { return error.empty(); }
};

/// Raw bits of `s` (LSB-aligned, unsigned); nullopt when the frame's dlc does not cover them.
[[nodiscard]] std::optional<std::uint64_t> extract_raw(const Signal& s, const CanFrame& frame);
/// Writes the low `s.length` bits of raw into the frame's payload (dlc untouched).
void insert_raw(const Signal& s, std::uint64_t raw, CanFrame& frame);

[[nodiscard]] double raw_to_physical(const Signal& s, std::uint64_t raw_bits);
/// Physical -> raw bits, with clamping; `clamped` set when the value was limited.
[[nodiscard]] std::uint64_t physical_to_raw(const Signal& s, double physical, bool& clamped);
/// Sign-extends raw bits per the signal's sign (float signals: the bits as an integer).
[[nodiscard]] std::int64_t raw_as_integer(const Signal& s, std::uint64_t raw_bits);

[[nodiscard]] DecodeResult decode_message(const Message& m, const CanFrame& frame);

/// Builds a frame with id, extended and dlc from `m`. Signals absent from `physical` are encoded
/// as raw 0. For multiplexed messages the multiplexer must be given.
[[nodiscard]] EncodeResult encode_message(const Message& m,
                                          const std::map<std::string, double>& physical);

}  // namespace sp::can
