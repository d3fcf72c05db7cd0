#include "vehicle_io/can/signal_codec.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace sp::can {
namespace {

// Calls fn(payload_pos, value_bit) for each bit; returns false if a bit is outside limit_bits.
template <typename Fn>
bool for_each_bit(const Signal& s, int limit_bits, Fn&& fn) {
  if (s.byte_order == ByteOrder::kIntel) {
    if (s.start_bit + s.length > limit_bits) return false;
    for (int i = 0; i < s.length; ++i) fn(s.start_bit + i, i);
    return true;
  }
  int pos = s.start_bit;
  for (int i = s.length - 1; i >= 0; --i) {
    if (pos < 0 || pos >= limit_bits) return false;
    fn(pos, i);
    pos = (pos % 8 == 0) ? pos + 15 : pos - 1;
  }
  return true;
}

std::uint64_t low_mask(int length) {
  return length >= 64 ? ~0ull : ((1ull << length) - 1ull);
}

}  // namespace

const DecodedSignal* DecodeResult::find(const std::string& name) const {
  for (const auto& d : signals) {
    if (d.signal->name == name) return &d;
  }
  return nullptr;
}

std::optional<std::uint64_t> extract_raw(const Signal& s, const CanFrame& frame) {
  std::uint64_t raw = 0;
  const int limit = std::min<int>(frame.dlc, kMaxDlc) * 8;
  const bool ok = for_each_bit(s, limit, [&](int pos, int bit) {
    if ((frame.data[static_cast<std::size_t>(pos / 8)] >> (pos % 8)) & 1u) raw |= 1ull << bit;
  });
  if (!ok) return std::nullopt;
  return raw;
}

void insert_raw(const Signal& s, std::uint64_t raw, CanFrame& frame) {
  for_each_bit(s, kMaxDlc * 8, [&](int pos, int bit) {
    auto& byte = frame.data[static_cast<std::size_t>(pos / 8)];
    const auto m = static_cast<std::uint8_t>(1u << (pos % 8));
    byte = ((raw >> bit) & 1ull) ? static_cast<std::uint8_t>(byte | m)
                                 : static_cast<std::uint8_t>(byte & ~m);
  });
}

std::int64_t raw_as_integer(const Signal& s, std::uint64_t raw) {
  if (s.is_signed && s.value_type == ValueType::kInteger && s.length < 64 &&
      ((raw >> (s.length - 1)) & 1ull)) {
    raw |= ~low_mask(s.length);
  }
  return static_cast<std::int64_t>(raw);
}

double raw_to_physical(const Signal& s, std::uint64_t raw) {
  double v = 0.0;
  switch (s.value_type) {
    case ValueType::kFloat32:
      v = static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(raw)));
      break;
    case ValueType::kFloat64:
      v = std::bit_cast<double>(raw);
      break;
    case ValueType::kInteger:
      v = s.is_signed ? static_cast<double>(raw_as_integer(s, raw)) : static_cast<double>(raw);
      break;
  }
  return v * s.factor + s.offset;
}

std::uint64_t physical_to_raw(const Signal& s, double physical, bool& clamped) {
  clamped = false;
  if (s.has_range() && (physical < s.minimum || physical > s.maximum)) {
    physical = std::clamp(physical, s.minimum, s.maximum);
    clamped = true;
  }
  const double scaled = (physical - s.offset) / s.factor;
  if (s.value_type == ValueType::kFloat32)
    return std::bit_cast<std::uint32_t>(static_cast<float>(scaled));
  if (s.value_type == ValueType::kFloat64) return std::bit_cast<std::uint64_t>(scaled);
  // Representable raw range, as doubles (exact for the bounds we compare against).
  const double lo = s.is_signed ? -std::ldexp(1.0, s.length - 1) : 0.0;
  const double hi =
      s.is_signed ? std::ldexp(1.0, s.length - 1) - 1.0 : std::ldexp(1.0, s.length) - 1.0;
  double r = std::nearbyint(scaled);
  if (r < lo || r > hi) {
    r = std::clamp(r, lo, hi);
    clamped = true;
  }
  if (s.is_signed) {
    const auto v =
        r >= 9.2e18 ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(r);
    return static_cast<std::uint64_t>(v) & low_mask(s.length);
  }
  return r >= 1.8e19 ? ~0ull : static_cast<std::uint64_t>(r);
}

DecodeResult decode_message(const Message& m, const CanFrame& frame) {
  DecodeResult out;
  out.dlc_mismatch = frame.dlc != m.dlc;
  std::optional<std::uint64_t> mux_value;
  if (const Signal* mux = m.multiplexer()) {
    if (auto raw = extract_raw(*mux, frame)) mux_value = *raw;
  }
  for (const auto& s : m.signals) {
    if (s.mux == MuxRole::kMultiplexed && (!mux_value || *mux_value != s.mux_value)) continue;
    const auto raw = extract_raw(s, frame);
    if (!raw) continue;
    out.signals.push_back({&s, raw_to_physical(s, *raw), raw_as_integer(s, *raw)});
  }
  return out;
}

EncodeResult encode_message(const Message& m, const std::map<std::string, double>& physical) {
  EncodeResult out;
  out.frame.id = m.id;
  out.frame.extended = m.extended;
  out.frame.dlc = static_cast<std::uint8_t>(std::min<int>(m.dlc, kMaxDlc));
  for (const auto& [name, value] : physical) {
    if (m.find_signal(name) == nullptr) {
      out.error = "message " + m.name + " has no signal " + name;
      return out;
    }
    if (!std::isfinite(value)) {
      out.error = "signal " + m.name + "." + name + ": value is not finite";
      return out;
    }
  }
  std::optional<std::uint64_t> mux_value;
  if (const Signal* mux = m.multiplexer()) {
    const auto it = physical.find(mux->name);
    if (it == physical.end()) {
      out.error = "message " + m.name + " is multiplexed: give its multiplexer " + mux->name;
      return out;
    }
    bool clamped = false;
    mux_value = physical_to_raw(*mux, it->second, clamped);
  }
  for (const auto& s : m.signals) {
    const auto it = physical.find(s.name);
    if (s.mux == MuxRole::kMultiplexed && *mux_value != s.mux_value) {
      if (it != physical.end()) {
        out.error = "signal " + m.name + "." + s.name + " belongs to multiplexer value " +
                    std::to_string(s.mux_value) + ", not " + std::to_string(*mux_value);
        return out;
      }
      continue;
    }
    if (it == physical.end()) continue;  // raw 0, already in the zeroed payload
    bool clamped = false;
    insert_raw(s, physical_to_raw(s, it->second, clamped), out.frame);
    if (clamped) out.clamped.push_back(s.name);
  }
  return out;
}

}  // namespace sp::can
