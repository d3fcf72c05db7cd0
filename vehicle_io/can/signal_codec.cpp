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

std::size_t index_of(const Message& m, const std::string& name) {
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    if (m.signals[i].name == name) return i;
  }
  return m.signals.size();
}

// Which signals a frame (or an encode request) carries. A multiplexed signal is present when
// its switch is present and the switch's raw value selects it; `switch_raw(i)` gives the raw
// value of switch i (nullopt when unknown). Switch chains are followed with a visiting mark,
// so a cycle (refused by validation) ends as "absent" instead of looping.
template <typename RawOf>
std::vector<bool> present_signals(const Message& m, RawOf&& switch_raw) {
  const std::size_t n = m.signals.size();
  enum : std::uint8_t { kUnknown, kVisiting, kYes, kNo };
  std::vector<std::uint8_t> st(n, kUnknown);
  std::vector<std::size_t> stack;
  for (std::size_t root = 0; root < n; ++root) {
    stack.push_back(root);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      const Signal& s = m.signals[i];
      if (st[i] == kYes || st[i] == kNo) {
        stack.pop_back();
        continue;
      }
      if (s.mux != MuxRole::kMultiplexed) {
        st[i] = kYes;
        stack.pop_back();
        continue;
      }
      const std::size_t sw = index_of(m, s.mux_switch);
      if (sw >= n || sw == i) {
        st[i] = kNo;
        stack.pop_back();
        continue;
      }
      if (st[sw] == kUnknown) {
        st[i] = kVisiting;
        stack.push_back(sw);
        continue;
      }
      if (st[sw] == kVisiting) {  // cycle
        st[i] = kNo;
        stack.pop_back();
        continue;
      }
      bool yes = false;
      if (st[sw] == kYes) {
        const std::optional<std::uint64_t> raw = switch_raw(sw);
        yes = raw && s.selected_by(*raw);
      }
      st[i] = yes ? kYes : kNo;
      stack.pop_back();
    }
  }
  std::vector<bool> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = st[i] == kYes;
  return out;
}

}  // namespace

bool Signal::selected_by(std::uint64_t switch_raw) const {
  for (const auto& [lo, hi] : mux_ranges) {
    if (switch_raw >= lo && switch_raw <= hi) return true;
  }
  return false;
}

const DecodedSignal* DecodeResult::find(const std::string& name) const {
  for (const auto& d : signals) {
    if (d.signal->name == name) return &d;
  }
  return nullptr;
}

std::optional<std::uint64_t> extract_raw(const Signal& s, const CanFrame& frame) {
  std::uint64_t raw = 0;
  const int limit = std::min<int>(frame.dlc, frame.fd ? kMaxFdLen : kMaxDlc) * 8;
  const bool ok = for_each_bit(s, limit, [&](int pos, int bit) {
    if ((frame.data[static_cast<std::size_t>(pos / 8)] >> (pos % 8)) & 1u) raw |= 1ull << bit;
  });
  if (!ok) return std::nullopt;
  return raw;
}

void insert_raw(const Signal& s, std::uint64_t raw, CanFrame& frame) {
  for_each_bit(s, kMaxFdLen * 8, [&](int pos, int bit) {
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
  if (frame.rtr) return out;  // a remote request carries no data: nothing to decode
  const std::vector<bool> present = present_signals(
      m, [&](std::size_t i) { return extract_raw(m.signals[i], frame); });
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    if (!present[i]) continue;
    const Signal& s = m.signals[i];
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
  out.frame.fd = m.fd;
  out.frame.dlc = static_cast<std::uint8_t>(std::clamp<int>(m.dlc, 0, m.fd ? kMaxFdLen : kMaxDlc));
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
  if (const Signal* mux = m.multiplexer(); mux != nullptr && !physical.contains(mux->name)) {
    out.error = "message " + m.name + " is multiplexed: give its multiplexer " + mux->name;
    return out;
  }
  const std::vector<bool> present =
      present_signals(m, [&](std::size_t i) -> std::optional<std::uint64_t> {
        const Signal& sw = m.signals[i];
        const auto it = physical.find(sw.name);
        if (it == physical.end()) return std::nullopt;
        bool clamped = false;
        return physical_to_raw(sw, it->second, clamped);
      });
  for (std::size_t i = 0; i < m.signals.size(); ++i) {
    const Signal& s = m.signals[i];
    const auto it = physical.find(s.name);
    if (it == physical.end()) continue;  // raw 0, already in the zeroed payload
    if (!present[i]) {
      const auto sw = physical.find(s.mux_switch);
      std::string now = "an absent switch";
      if (sw != physical.end()) {
        bool clamped = false;
        now = std::to_string(physical_to_raw(*m.find_signal(s.mux_switch), sw->second, clamped));
      }
      out.error = "signal " + m.name + "." + s.name + " belongs to multiplexer value " +
                  std::to_string(s.mux_value) + " of " + s.mux_switch + ", not " + now;
      return out;
    }
    bool clamped = false;
    insert_raw(s, physical_to_raw(s, it->second, clamped), out.frame);
    if (clamped) out.clamped.push_back(s.name);
  }
  return out;
}

}  // namespace sp::can
