#include "vehicle_io/can/message_checker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "vehicle_io/can/checksum.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::can {
namespace {

std::uint64_t key(std::uint32_t id, bool extended) {
  return (static_cast<std::uint64_t>(extended) << 32) | id;
}

bool received_by(const Message& m, const std::string& node) {
  if (node.empty()) return true;
  if (m.sender == node) return false;
  return std::any_of(m.signals.begin(), m.signals.end(), [&](const Signal& s) {
    return std::find(s.receivers.begin(), s.receivers.end(), node) != s.receivers.end();
  });
}

}  // namespace

void MessageCheckerConfig::validate() const {
  if (!(timeout_cycles >= 1.0) || !std::isfinite(timeout_cycles)) {
    throw std::invalid_argument("MessageCheckerConfig.timeout_cycles must be >= 1");
  }
  if (!(min_timeout_s >= 0.0) || !std::isfinite(min_timeout_s)) {
    throw std::invalid_argument("MessageCheckerConfig.min_timeout_s must be >= 0");
  }
}

const char* to_string(FrameVerdict v) {
  switch (v) {
    case FrameVerdict::kOk:
      return "ok";
    case FrameVerdict::kIgnored:
      return "ignored";
    case FrameVerdict::kUnknownId:
      return "unknown id";
    case FrameVerdict::kMalformed:
      return "malformed";
    case FrameVerdict::kBadChecksum:
      return "bad checksum";
    case FrameVerdict::kBadCounter:
      return "bad counter";
  }
  return "?";
}

const MessageHealth* BusHealth::find(const std::string& name) const {
  for (const auto& m : messages) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

bool BusHealth::any_timed_out() const {
  return std::any_of(messages.begin(), messages.end(),
                     [](const MessageHealth& m) { return m.timed_out; });
}

std::uint64_t BusHealth::total_errors() const {
  std::uint64_t n = unknown_id + malformed;
  for (const auto& m : messages) n += m.counter_errors + m.checksum_errors;
  return n;
}

MessageChecker::MessageChecker(const Database& db, const std::string& rx_node,
                               MessageCheckerConfig config)
    : db_(db), config_(std::move(config)) {
  config_.validate();
  for (const auto& m : db_.messages) {
    if (!received_by(m, rx_node)) continue;
    Watched w;
    w.message = &m;
    w.counter = m.find_signal(config_.counter_signal);
    w.checksum = m.find_signal(config_.checksum_signal);
    if (w.checksum != nullptr &&
        (w.checksum->length != 8 ||
         w.checksum->start_bit % 8 != (w.checksum->byte_order == ByteOrder::kIntel ? 0 : 7))) {
      throw std::invalid_argument(db_.source + ": " + m.name + "." + w.checksum->name +
                                  " must be one whole byte");
    }
    if (m.cycle_time_s)
      w.timeout_s = std::max(config_.timeout_cycles * *m.cycle_time_s, config_.min_timeout_s);
    w.health.name = m.name;
    w.health.id = m.id;
    w.health.extended = m.extended;
    w.health.timeout_s = w.timeout_s;
    watched_[key(m.id, m.extended)] = std::move(w);
  }
}

bool MessageChecker::timed_out(const Watched& w, double now_s) const {
  return !w.last_ok_s || (now_s - *w.last_ok_s) > w.timeout_s;
}

FrameVerdict MessageChecker::check(const CanFrame& frame, double now_s) {
  ++total_;
  if (!is_well_formed(frame) || frame.error_frame) {
    ++malformed_;
    return FrameVerdict::kMalformed;
  }
  const Message* m = db_.find(frame.id, frame.extended);
  if (m == nullptr) {
    ++unknown_;
    return FrameVerdict::kUnknownId;
  }
  const auto it = watched_.find(key(frame.id, frame.extended));
  if (it == watched_.end()) {
    ++ignored_;
    return FrameVerdict::kIgnored;
  }
  Watched& w = it->second;
  if (frame.rtr || frame.dlc != m->dlc) {
    ++malformed_;
    ++w.health.malformed;
    return FrameVerdict::kMalformed;
  }
  if (w.checksum != nullptr) {
    const auto got = extract_raw(*w.checksum, frame);
    if (!got || *got != speedpilot_checksum(frame, w.checksum->start_bit / 8)) {
      ++w.health.checksum_errors;
      return FrameVerdict::kBadChecksum;
    }
  }
  FrameVerdict verdict = FrameVerdict::kOk;
  if (w.counter != nullptr) {
    const std::uint64_t c = extract_raw(*w.counter, frame).value_or(0);
    const std::uint64_t modulus = 1ull << std::min(w.counter->length, 63);
    const bool fresh = timed_out(w, now_s);
    if (!fresh && w.last_counter && c != (*w.last_counter + 1) % modulus) {
      ++w.health.counter_errors;
      verdict = FrameVerdict::kBadCounter;
    }
    w.last_counter = c;
  }
  if (verdict == FrameVerdict::kOk) {
    w.last_ok_s = now_s;
    ++w.health.received_ok;
  }
  return verdict;
}

BusHealth MessageChecker::snapshot(double now_s) const {
  BusHealth h;
  h.unknown_id = unknown_;
  h.malformed = malformed_;
  h.ignored = ignored_;
  h.total = total_;
  for (const auto& [k, w] : watched_) {
    MessageHealth m = w.health;
    m.age_s = w.last_ok_s ? now_s - *w.last_ok_s : std::numeric_limits<double>::infinity();
    m.timed_out = timed_out(w, now_s);
    h.messages.push_back(std::move(m));
  }
  return h;
}

}  // namespace sp::can
