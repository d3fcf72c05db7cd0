#include "vehicle_io/can/socketcan_bus.h"

#include <fcntl.h>
#include <libsocketcan.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sp::can {

bool can_interface_exists(const std::string& interface_name) {
  return if_nametoindex(interface_name.c_str()) != 0;
}

SocketCanBus::SocketCanBus(const std::string& interface_name) : ifname_(interface_name) {
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("SocketCAN " + ifname_ + ": " + what + ": " + reason);
  };
  if (ifname_.empty() || ifname_.size() >= IFNAMSIZ) {
    throw std::runtime_error("SocketCAN: bad interface name '" + ifname_ + "'");
  }
  const unsigned index = if_nametoindex(ifname_.c_str());
  if (index == 0) fail("no such interface");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) fail("socket(PF_CAN, CAN_RAW)");
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail("bind");
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

bool SocketCanBus::send(const CanFrame& frame) {
  if (!is_well_formed(frame) || frame.fd) {  // a raw CAN_RAW socket carries classic frames
    ++stats_.send_failures;
    return false;
  }
  can_frame raw{};
  raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0u) | (frame.rtr ? CAN_RTR_FLAG : 0u);
  raw.can_dlc = frame.dlc;
  std::memcpy(raw.data, frame.data.data(), frame.dlc);
  const ssize_t n = ::write(fd_, &raw, sizeof raw);
  if (n != static_cast<ssize_t>(sizeof raw)) {
    ++stats_.send_failures;  // ENOBUFS when the tx queue is full, ENETDOWN, ...
    return false;
  }
  ++stats_.sent;
  return true;
}

std::optional<CanFrame> SocketCanBus::receive() {
  can_frame raw{};
  const ssize_t n = ::recv(fd_, &raw, sizeof raw, MSG_DONTWAIT);
  if (n < 0) return std::nullopt;  // EAGAIN: nothing waiting
  if (n != static_cast<ssize_t>(sizeof raw) || raw.can_dlc > kMaxDlc) {
    ++stats_.rx_dropped;
    return std::nullopt;
  }
  CanFrame f;
  f.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
  f.rtr = (raw.can_id & CAN_RTR_FLAG) != 0;
  f.error_frame = (raw.can_id & CAN_ERR_FLAG) != 0;
  f.id = raw.can_id & (f.error_frame ? CAN_ERR_MASK : f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.dlc = raw.can_dlc;
  std::memcpy(f.data.data(), raw.data, f.dlc);
  ++stats_.received;
  return f;
}

bool SocketCanBus::wait_readable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
}

std::optional<std::string> SocketCanBus::controller_state() const {
  int state = 0;
  if (can_get_state(ifname_.c_str(), &state) != 0) return std::nullopt;
  switch (state) {
    case CAN_STATE_ERROR_ACTIVE:
      return "error-active";
    case CAN_STATE_ERROR_WARNING:
      return "error-warning";
    case CAN_STATE_ERROR_PASSIVE:
      return "error-passive";
    case CAN_STATE_BUS_OFF:
      return "bus-off";
    case CAN_STATE_STOPPED:
      return "stopped";
    case CAN_STATE_SLEEPING:
      return "sleeping";
    default:
      return "unknown";
  }
}

}  // namespace sp::can
