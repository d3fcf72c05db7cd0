// One classic CAN 2.0 frame as every back-end (virtual bus, SocketCAN, candump log) carries it.
//
// Contract: `id` holds the 11-bit (standard) or 29-bit (extended) identifier without flag bits;
// `extended` says which. `dlc` is 0..8 and only data[0..dlc-1] is meaningful; bytes past the dlc
// are kept zero by every producer in this library so frames compare equal byte for byte.
// CAN FD is not carried (no car we drive needs it); readers refuse FD input with a clear error.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sp::can {

inline constexpr std::uint32_t kStandardIdMask = 0x7FFu;
inline constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFFu;
inline constexpr std::uint8_t kMaxDlc = 8;

struct CanFrame {
  std::uint32_t id = 0;
  bool extended = false;
  bool rtr = false;          ///< remote transmission request (no data)
  bool error_frame = false;  ///< controller error frame (id holds the error class bits)
  std::uint8_t dlc = 0;
  std::array<std::uint8_t, kMaxDlc> data{};

  friend bool operator==(const CanFrame&, const CanFrame&) = default;
};

/// True when id fits its format (11 or 29 bits) and dlc <= 8.
[[nodiscard]] inline bool is_well_formed(const CanFrame& f) {
  const std::uint32_t mask = f.extended ? kExtendedIdMask : kStandardIdMask;
  return (f.id & ~mask) == 0 && f.dlc <= kMaxDlc;
}

/// "123#DEADBEEF" (candump's compact form, uppercase hex, 3 or 8 id digits).
[[nodiscard]] std::string to_compact_string(const CanFrame& f);

}  // namespace sp::can
