// One CAN frame as every back-end (virtual bus, SocketCAN, candump log) carries it: classic
// CAN 2.0 (CC) or CAN FD.
//
// Contract: `id` holds the 11-bit (standard) or 29-bit (extended) identifier without flag bits;
// `extended` says which. `dlc` is the payload length in bytes: 0..8 for a classic frame, 0..64
// for an FD frame (`fd`), and only data[0..dlc-1] is meaningful; bytes past the dlc are kept zero
// by every producer in this library so frames compare equal byte for byte. A remote frame
// (`rtr`, classic only) carries no data; its dlc is the requested length. `len8_dlc` is the raw
// DLC 9..15 a classic 8-byte frame may carry on the wire (can-utils' "_X" suffix), else 0.
// The SocketCAN back-end (a classic CAN_RAW socket) refuses FD frames; the virtual bus carries them.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sp::can {

inline constexpr std::uint32_t kStandardIdMask = 0x7FFu;
inline constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFFu;
inline constexpr std::uint8_t kMaxDlc = 8;     ///< classic CAN payload bytes
inline constexpr std::uint8_t kMaxFdLen = 64;  ///< CAN FD payload bytes
inline constexpr std::uint8_t kFdFlagBrs = 0x1;  ///< CANFD_BRS: bit rate switch
inline constexpr std::uint8_t kFdFlagEsi = 0x2;  ///< CANFD_ESI: error state indicator

struct CanFrame {
  std::uint32_t id = 0;
  bool extended = false;
  bool rtr = false;          ///< remote transmission request (no data, classic only)
  bool error_frame = false;  ///< controller error frame (id holds the error class bits)
  bool fd = false;           ///< CAN FD frame
  std::uint8_t fd_flags = 0;  ///< FD only: kFdFlagBrs | kFdFlagEsi (can-utils' flags nibble)
  std::uint8_t dlc = 0;       ///< payload length in bytes
  std::uint8_t len8_dlc = 0;  ///< classic, dlc 8 only: raw DLC 9..15, else 0
  std::array<std::uint8_t, kMaxFdLen> data{};

  friend bool operator==(const CanFrame&, const CanFrame&) = default;
};

/// True when id fits its format (11 or 29 bits), dlc fits (8 classic, 64 FD), an FD frame is
/// not remote, and len8_dlc is 0 or 9..15 on an 8-byte classic frame.
[[nodiscard]] inline bool is_well_formed(const CanFrame& f) {
  const std::uint32_t mask = f.extended ? kExtendedIdMask : kStandardIdMask;
  if ((f.id & ~mask) != 0) return false;
  if (f.fd) return f.dlc <= kMaxFdLen && !f.rtr && f.len8_dlc == 0 && f.fd_flags <= 0xF;
  return f.dlc <= kMaxDlc && f.fd_flags == 0 &&
         (f.len8_dlc == 0 || (f.dlc == kMaxDlc && f.len8_dlc > 8 && f.len8_dlc <= 15));
}

/// can-utils' compact form (lib.c snprintf_canframe), uppercase hex, 3 or 8 id digits:
/// "123#DEADBEEF", "123#R", "123#R8", "123#1122334455667788_C", FD "123##1AABB".
[[nodiscard]] std::string to_compact_string(const CanFrame& f);

}  // namespace sp::can
