// An in-process CAN bus: any number of endpoints, each seeing every frame the others send, in
// send order. Deterministic and single-threaded (no threads, no clocks): what a test or the
// simulator sends is exactly what the other side receives on its next receive() calls.
//
// Each endpoint's receive queue holds at most `rx_queue_capacity` frames; beyond that new
// frames are dropped and counted (as a real controller's FIFO would). The bus must outlive its
// endpoints. A tap (optional) sees every frame put on the bus, e.g. for a candump log writer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vehicle_io/can/can_bus.h"

namespace sp::can {

class VirtualBus;

class VirtualBusEndpoint final : public CanBus {
 public:
  ~VirtualBusEndpoint() override;
  VirtualBusEndpoint(const VirtualBusEndpoint&) = delete;
  VirtualBusEndpoint& operator=(const VirtualBusEndpoint&) = delete;

  bool send(const CanFrame& frame) override;
  [[nodiscard]] std::optional<CanFrame> receive() override;
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] BusStats stats() const override { return stats_; }
  [[nodiscard]] std::size_t pending() const { return queue_.size(); }

 private:
  friend class VirtualBus;
  VirtualBusEndpoint(VirtualBus& bus, std::string name) : bus_(bus), name_(std::move(name)) {}
  void deliver(const CanFrame& frame);

  VirtualBus& bus_;
  std::string name_;
  std::deque<CanFrame> queue_;
  BusStats stats_;
};

class VirtualBus {
 public:
  explicit VirtualBus(std::string name = "vbus0", std::size_t rx_queue_capacity = 4096)
      : name_(std::move(name)), capacity_(rx_queue_capacity) {}
  VirtualBus(const VirtualBus&) = delete;
  VirtualBus& operator=(const VirtualBus&) = delete;

  /// A new endpoint; its name() is the bus name (what candump logs show as the interface).
  [[nodiscard]] std::unique_ptr<VirtualBusEndpoint> connect();
  void set_tap(std::function<void(const CanFrame&)> tap) { tap_ = std::move(tap); }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::size_t endpoint_count() const { return endpoints_.size(); }
  /// Frames put on the bus since it was made.
  [[nodiscard]] std::uint64_t frames_carried() const { return carried_; }

 private:
  friend class VirtualBusEndpoint;
  void broadcast(const VirtualBusEndpoint& from, const CanFrame& frame);
  void detach(const VirtualBusEndpoint* e);

  std::string name_;
  std::size_t capacity_;
  std::vector<VirtualBusEndpoint*> endpoints_;
  std::function<void(const CanFrame&)> tap_;
  std::uint64_t carried_ = 0;
};

}  // namespace sp::can
