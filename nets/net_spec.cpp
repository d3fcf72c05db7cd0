#include "nets/net_spec.h"

#include <algorithm>
#include <stdexcept>

namespace sp::nets {

Arch arch_from_string(const std::string& name) {
  if (name == "vanilla") return Arch::kVanilla;
  if (name == "lstm") return Arch::kLstm;
  if (name == "lstm_lp") return Arch::kLstmLp;
  if (name == "lateral") return Arch::kLateral;
  throw std::invalid_argument("unknown arch '" + name + "' (expected vanilla, lstm, lstm_lp or lateral)");
}

std::string to_string(Arch arch) {
  switch (arch) {
    case Arch::kVanilla: return "vanilla";
    case Arch::kLstm: return "lstm";
    case Arch::kLstmLp: return "lstm_lp";
    case Arch::kLateral: return "lateral";
  }
  return "?";
}

namespace {

// Sizes in 64 bits, capped: every product below stays far from overflow because each factor is
// bounded by NetLimits first.
std::int64_t conv_out(std::int64_t size, const ConvSpec& c) { return (size - c.kernel) / c.stride + 1; }

}  // namespace

void NetSpec::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("net spec: " + what); };
  auto in_range = [&](std::int64_t v, std::int64_t lo, std::int64_t hi, const std::string& what) {
    if (v < lo || v > hi)
      fail(what + " = " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  in_range(input_h, 1, NetLimits::kMaxInputPixels, "input_h");
  in_range(input_w, 1, NetLimits::kMaxInputPixels, "input_w");
  if (convs.empty()) fail("convs is empty");
  in_range(static_cast<std::int64_t>(convs.size()), 1, NetLimits::kMaxConvs, "convs (count)");
  std::int64_t h = input_h, w = input_w, activations = 0;
  for (std::size_t i = 0; i < convs.size(); ++i) {
    const ConvSpec& c = convs[i];
    const std::string at = "convs[" + std::to_string(i) + "]";
    in_range(c.out_channels, 1, NetLimits::kMaxChannels, at + ".out_channels");
    in_range(c.kernel, 1, NetLimits::kMaxKernel, at + ".kernel");
    in_range(c.stride, 1, NetLimits::kMaxStride, at + ".stride");
    if (h < c.kernel || w < c.kernel) fail(at + " shrinks the map below 1x1");
    h = conv_out(h, c);
    w = conv_out(w, c);
    activations += c.out_channels * h * w;
    if (activations > NetLimits::kMaxActivations)
      fail(at + ": the conv maps hold more than " + std::to_string(NetLimits::kMaxActivations) + " values per frame");
  }
  in_range(static_cast<std::int64_t>(fc.size()), 0, NetLimits::kMaxFcLayers, "fc (count)");
  for (std::size_t i = 0; i < fc.size(); ++i) in_range(fc[i], 1, NetLimits::kMaxWidth, "fc[" + std::to_string(i) + "]");
  in_range(temporal, 0, NetLimits::kMaxWidth, "temporal");
  if (is_speed(arch) && (fc.size() != 2 || temporal < 1))
    fail("SpeedNet needs exactly 2 hidden FC layers and temporal >= 1 (3 FC + 1 LSTM in all)");
  if (arch == Arch::kLateral && temporal != 0) fail("LateralNet has no temporal layer (temporal must be 0)");
  if (ego_head && !is_recurrent(arch)) fail("ego_head: only SpeedNet with LSTM (lstm, lstm_lp) has an ego-speed head");
  if (motion_input && !is_speed(arch)) fail("motion_input: only SpeedNet (vanilla, lstm, lstm_lp) has a motion input");
  const std::int64_t n = parameter_count();
  if (n > NetLimits::kMaxParameters)
    fail(std::to_string(n) + " parameters, more than the " + std::to_string(NetLimits::kMaxParameters) + " allowed");
}

std::int64_t NetSpec::parameter_count() const {
  // Each term is bounded (channels <= 2048, kernel <= 64, widths <= 65536, flat <= 1e8), so the
  // sum fits in 64 bits; it is clamped to the limit + 1 as soon as it passes the limit.
  const std::int64_t cap = NetLimits::kMaxParameters + 1;
  std::int64_t n = 0, c = input_channels(), h = input_h, w = input_w;
  auto add = [&](std::int64_t x) { n = std::min(cap, n + std::min(cap, x)); };
  for (const ConvSpec& s : convs) {
    add(static_cast<std::int64_t>(s.out_channels) * c * s.kernel * s.kernel + s.out_channels);
    c = s.out_channels;
    h = conv_out(h, s);
    w = conv_out(w, s);
  }
  const std::int64_t flat = std::min(cap, c * h * w);
  auto linear = [&](std::int64_t in, std::int64_t out) {
    add(std::min(cap, in * out) + out);
    return out;
  };
  std::int64_t width = flat;
  for (int f : fc) width = linear(width, f);
  if (is_recurrent(arch)) {
    add(4 * static_cast<std::int64_t>(temporal) * (width + temporal) + 8 * static_cast<std::int64_t>(temporal));
    width = temporal;
  } else if (is_speed(arch)) {
    width = linear(width, temporal);
  }
  if (ego_head) linear(width, 1);
  linear(width, 1);
  return n;
}

NetSpec default_spec(Arch arch) {
  NetSpec s;
  s.arch = arch;
  if (is_speed(arch)) {
    s.convs = {{/*out_channels=*/16, /*kernel=*/7, /*stride=*/3}, {24, 5, 2}, {32, 5, 2}, {48, 3, 2},
               {48, 3, 1}, {48, 3, 1}, {48, 3, 1}};
    s.fc = {100, 50};
    s.temporal = 32;
  } else {
    s.convs = {{/*out_channels=*/12, /*kernel=*/7, /*stride=*/3}, {16, 5, 2}, {24, 5, 2}, {32, 3, 2},
               {32, 3, 1}};
    s.fc = {64};
    s.temporal = 0;
  }
  return s;
}

}  // namespace sp::nets
