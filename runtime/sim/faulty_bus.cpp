#include "runtime/sim/faulty_bus.h"

#include "vehicle_io/can/checksum.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::rt {

bool FaultyBus::corrupt_counter(can::CanFrame& frame) const {
  const can::Message* m = db_.find(frame.id, frame.extended);
  if (m == nullptr) return false;
  const can::Signal* counter = m->find_signal("COUNTER");
  const can::Signal* checksum = m->find_signal("CHECKSUM");
  if (counter == nullptr) return false;
  const auto raw = can::extract_raw(*counter, frame);
  if (!raw) return false;
  const std::uint64_t mask = (std::uint64_t{1} << counter->length) - 1;
  can::insert_raw(*counter, (*raw + 2) & mask, frame);  // a jump: one lost frame's worth + 1
  if (checksum != nullptr) {
    const int byte = checksum->start_bit / 8;
    frame.data[static_cast<std::size_t>(byte)] = can::speedpilot_checksum(frame, byte);
  }
  return true;
}

std::optional<can::CanFrame> FaultyBus::receive() {
  while (auto f = inner_.receive()) {
    if (!active_) return f;
    if (drop_.count(f->id) != 0) {
      ++dropped_;
      continue;
    }
    // Every other frame: a constant offset would only re-synchronise the receiver once.
    if (skip_.count(f->id) != 0 && (flip_ = !flip_) && corrupt_counter(*f)) ++corrupted_;
    return f;
  }
  return std::nullopt;
}

}  // namespace sp::rt
