// A CanBus decorator that corrupts what one endpoint receives: the bus faults of the fault
// matrix, injected on real frames so the MessageChecker (not the harness) detects them.
//
//   drop(id)            frames with this id are lost (message loss, heartbeat loss)
//   skip_counter(id)    on every other frame of this id the rolling counter jumps by 2 and the
//                       checksum is recomputed, so only the counter check fails, on most
//                       frames (bad counters)
// Faults apply while enabled (set_active); send() and everything else pass through.
//
// Contract: never throws; frames of other ids are untouched. The inner bus must outlive it.
#pragma once

#include <cstdint>
#include <set>

#include "vehicle_io/can/can_bus.h"
#include "vehicle_io/can/dbc_database.h"

namespace sp::rt {

class FaultyBus final : public can::CanBus {
 public:
  explicit FaultyBus(can::CanBus& inner, const can::Database& db) : inner_(inner), db_(db) {}

  void drop(std::uint32_t id) { drop_.insert(id); }
  void skip_counter(std::uint32_t id) { skip_.insert(id); }
  void set_active(bool active) { active_ = active; }
  [[nodiscard]] bool active() const { return active_; }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }
  [[nodiscard]] std::uint64_t corrupted() const { return corrupted_; }

  bool send(const can::CanFrame& frame) override { return inner_.send(frame); }
  [[nodiscard]] std::optional<can::CanFrame> receive() override;
  [[nodiscard]] std::string name() const override { return inner_.name(); }
  [[nodiscard]] can::BusStats stats() const override { return inner_.stats(); }

 private:
  bool corrupt_counter(can::CanFrame& frame) const;

  can::CanBus& inner_;
  const can::Database& db_;
  std::set<std::uint32_t> drop_;
  std::set<std::uint32_t> skip_;
  bool active_ = false;
  bool flip_ = false;
  std::uint64_t dropped_ = 0;
  std::uint64_t corrupted_ = 0;
};

}  // namespace sp::rt
