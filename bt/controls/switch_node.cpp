#include "bt/controls/switch_node.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace sp::bt::detail {

namespace {

template <typename T>
bool readNumber(const std::string& text, const ScriptingEnums* enums, T& out) {
  if (enums != nullptr) {
    if (const auto it = enums->find(text); it != enums->end()) {
      out = static_cast<T>(it->second);
      return true;
    }
  }
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

bool switchCaseMatches(const std::string& variable, const std::string& value,
                       const ScriptingEnums* enums) {
  if (variable == value) return true;
  int a = 0;
  int b = 0;
  if (readNumber(variable, enums, a) && readNumber(value, enums, b) && a == b) return true;
  double x = 0.0;
  double y = 0.0;
  return readNumber(variable, enums, x) && readNumber(value, enums, y) &&
         std::abs(x - y) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

}  // namespace sp::bt::detail
