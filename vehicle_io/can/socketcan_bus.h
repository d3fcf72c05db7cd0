// SocketCAN back-end: a CAN_RAW socket bound to one interface ("can0", "vcan0").
//
// Construction opens and binds the socket (non-blocking) and throws std::runtime_error naming
// the interface and the OS error when it cannot: that is configuration time. At runtime send()
// and receive() never throw; failures are counted in stats(). Own frames are not received
// (CAN_RAW_RECV_OWN_MSGS off, the kernel default). CAN FD frames are not enabled on the socket.
#pragma once

#include <optional>
#include <string>

#include "vehicle_io/can/can_bus.h"

namespace sp::can {

class SocketCanBus final : public CanBus {
 public:
  explicit SocketCanBus(const std::string& interface_name);
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  bool send(const CanFrame& frame) override;
  [[nodiscard]] std::optional<CanFrame> receive() override;
  [[nodiscard]] std::string name() const override { return ifname_; }
  [[nodiscard]] BusStats stats() const override { return stats_; }

  /// Waits up to timeout_ms for a frame to be readable (for device loops, not simulations).
  [[nodiscard]] bool wait_readable(int timeout_ms) const;

  /// Controller state from libsocketcan ("error-active", "bus-off", ...); nullopt for virtual
  /// interfaces (vcan has no controller) or when the state cannot be read.
  [[nodiscard]] std::optional<std::string> controller_state() const;

 private:
  std::string ifname_;
  int fd_ = -1;
  BusStats stats_;
};

/// True when the network interface exists (e.g. `vcan0` after `ip link add vcan0 type vcan`).
[[nodiscard]] bool can_interface_exists(const std::string& interface_name);

}  // namespace sp::can
