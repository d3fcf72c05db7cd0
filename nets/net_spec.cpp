#include "nets/net_spec.h"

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

void NetSpec::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("net spec: " + what); };
  if (input_h < 1 || input_w < 1) fail("input_h/input_w must be positive");
  if (convs.empty()) fail("convs is empty");
  int h = input_h, w = input_w;
  for (std::size_t i = 0; i < convs.size(); ++i) {
    const ConvSpec& c = convs[i];
    const std::string at = "convs[" + std::to_string(i) + "]";
    if (c.out_channels < 1) fail(at + ".out_channels must be >= 1");
    if (c.kernel < 1) fail(at + ".kernel must be >= 1");
    if (c.stride < 1) fail(at + ".stride must be >= 1");
    h = (h - c.kernel) / c.stride + 1;
    w = (w - c.kernel) / c.stride + 1;
    if (h < 1 || w < 1) fail(at + " shrinks the map below 1x1");
  }
  for (std::size_t i = 0; i < fc.size(); ++i)
    if (fc[i] < 1) fail("fc[" + std::to_string(i) + "] must be >= 1");
  if (is_speed(arch) && (fc.size() != 2 || temporal < 1))
    fail("SpeedNet needs exactly 2 hidden FC layers and temporal >= 1 (3 FC + 1 LSTM in all)");
  if (arch == Arch::kLateral && temporal != 0) fail("LateralNet has no temporal layer (temporal must be 0)");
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
