#include "bt/string_conversion.h"

#include <cxxabi.h>

#include <array>
#include <charconv>
#include <cstdlib>
#include <memory>

namespace sp::bt {

std::string demangle(const std::type_info& info) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(info.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(info.name());
}

namespace {

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

template <typename T>
T parseNumber(std::string_view text, const char* type_name) {
  const std::string_view body = trimmed(text);
  T value{};
  const char* first = body.data();
  const char* last = body.data() + body.size();
  if (!body.empty() && body.front() == '+') ++first;  // from_chars refuses a leading '+'
  const auto [end, ec] = std::from_chars(first, last, value);
  if (body.empty() || ec != std::errc() || end != last) {
    throw RuntimeError("cannot convert \"" + std::string(text) + "\" to " + type_name);
  }
  return value;
}

}  // namespace

template <> int convertFromString<int>(std::string_view text) {
  return parseNumber<int>(text, "int");
}
template <> long convertFromString<long>(std::string_view text) {
  return parseNumber<long>(text, "long");
}
template <> unsigned convertFromString<unsigned>(std::string_view text) {
  if (!trimmed(text).empty() && trimmed(text).front() == '-') {
    throw RuntimeError("cannot convert \"" + std::string(text) + "\" to unsigned int");
  }
  return parseNumber<unsigned>(text, "unsigned int");
}
template <> unsigned long convertFromString<unsigned long>(std::string_view text) {
  if (!trimmed(text).empty() && trimmed(text).front() == '-') {
    throw RuntimeError("cannot convert \"" + std::string(text) + "\" to unsigned long");
  }
  return parseNumber<unsigned long>(text, "unsigned long");
}
template <> double convertFromString<double>(std::string_view text) {
  return parseNumber<double>(text, "double");
}
template <> float convertFromString<float>(std::string_view text) {
  return parseNumber<float>(text, "float");
}
template <> bool convertFromString<bool>(std::string_view text) {
  const std::string_view body = trimmed(text);
  if (body == "true" || body == "True" || body == "TRUE" || body == "1") return true;
  if (body == "false" || body == "False" || body == "FALSE" || body == "0") return false;
  throw RuntimeError("cannot convert \"" + std::string(text) + "\" to bool");
}
template <> std::string convertFromString<std::string>(std::string_view text) {
  return std::string(text);
}

std::string formatDouble(double value) {
  std::array<char, 64> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::to_string(value);
}

}  // namespace sp::bt
