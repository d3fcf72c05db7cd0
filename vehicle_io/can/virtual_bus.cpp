#include "vehicle_io/can/virtual_bus.h"

#include <algorithm>

namespace sp::can {

VirtualBusEndpoint::~VirtualBusEndpoint() {
  bus_.detach(this);
}

bool VirtualBusEndpoint::send(const CanFrame& frame) {
  if (!is_well_formed(frame)) {
    ++stats_.send_failures;
    return false;
  }
  CanFrame clean = frame;  // bytes past the dlc are not on the wire
  for (std::size_t i = frame.dlc; i < clean.data.size(); ++i) clean.data[i] = 0;
  bus_.broadcast(*this, clean);
  ++stats_.sent;
  return true;
}

std::optional<CanFrame> VirtualBusEndpoint::receive() {
  if (queue_.empty()) return std::nullopt;
  CanFrame f = queue_.front();
  queue_.pop_front();
  ++stats_.received;
  return f;
}

void VirtualBusEndpoint::deliver(const CanFrame& frame) {
  if (queue_.size() >= bus_.capacity_) {
    ++stats_.rx_dropped;
    return;
  }
  queue_.push_back(frame);
}

std::unique_ptr<VirtualBusEndpoint> VirtualBus::connect() {
  auto e = std::unique_ptr<VirtualBusEndpoint>(new VirtualBusEndpoint(*this, name_));
  endpoints_.push_back(e.get());
  return e;
}

void VirtualBus::broadcast(const VirtualBusEndpoint& from, const CanFrame& frame) {
  ++carried_;
  if (tap_) tap_(frame);
  for (VirtualBusEndpoint* e : endpoints_) {
    if (e != &from) e->deliver(frame);
  }
}

void VirtualBus::detach(const VirtualBusEndpoint* e) {
  endpoints_.erase(std::remove(endpoints_.begin(), endpoints_.end(), e), endpoints_.end());
}

}  // namespace sp::can
