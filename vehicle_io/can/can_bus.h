// One CAN bus endpoint, whatever carries it (in-process VirtualBus, SocketCAN raw socket).
//
// Contract: send() queues one frame for the bus and returns false (never throws) when the
// frame is not well formed or the back-end cannot take it now; the failure is counted in
// stats(). receive() never blocks: it returns the next frame another endpoint put on the bus,
// or nullopt when none is waiting. An endpoint does not receive its own frames.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "vehicle_io/can/can_frame.h"

namespace sp::can {

struct BusStats {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t send_failures = 0;  ///< rejected or could not be written
  std::uint64_t rx_dropped = 0;     ///< overflowed the receive queue / unreadable frames
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  virtual bool send(const CanFrame& frame) = 0;
  [[nodiscard]] virtual std::optional<CanFrame> receive() = 0;
  [[nodiscard]] virtual std::string name() const = 0;  ///< interface name for logs ("vcan0")
  [[nodiscard]] virtual BusStats stats() const = 0;
};

}  // namespace sp::can
