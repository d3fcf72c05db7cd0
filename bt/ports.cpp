#include "bt/ports.h"

namespace sp::bt {

std::string_view toStr(PortDirection direction) {
  switch (direction) {
    case PortDirection::INPUT: return "Input";
    case PortDirection::OUTPUT: return "Output";
    case PortDirection::INOUT: return "InOut";
  }
  return "Input";
}

std::optional<std::string> blackboardPointer(std::string_view attribute_value) {
  std::string_view text = attribute_value;
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  if (text.size() < 3 || text.front() != '{' || text.back() != '}') return std::nullopt;
  const std::string_view key = text.substr(1, text.size() - 2);
  if (key.find_first_of("{}") != std::string_view::npos) return std::nullopt;
  return std::string(key);
}

}  // namespace sp::bt
