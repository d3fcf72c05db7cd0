// String <-> value conversion for port literals and blackboard entries (BT.CPP's
// convertFromString / toStr).
//
// Contract:
//   convertFromString<T>(text) returns the value or throws RuntimeError naming the text and type.
//   Built-in: int, long, unsigned, unsigned long, double, float, bool ("true"/"false"/"1"/"0"),
//   std::string. A user type gets string literals by specializing, before first use:
//       template <> Pose2 sp::bt::convertFromString<Pose2>(std::string_view text) { ... }
//   Without a specialization a literal for that type is a load error; the value can still come
//   from the blackboard.
//   toStr(value) gives the text written for default values in TreeNodesModel and tree dumps;
//   specialize it for user types whose ports declare defaults.
//   typeName<T>() is the type name written in TreeNodesModel ("int", "double", "std::string").
#pragma once

#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>

#include "bt/errors.h"

namespace sp::bt {

/// Demangled C++ name of a type_info (e.g. "sp::Pose2").
std::string demangle(const std::type_info& info);

template <typename T>
T convertFromString(std::string_view text) {
  throw RuntimeError("no convertFromString specialization for type '" + demangle(typeid(T)) +
                     "', cannot convert \"" + std::string(text) + "\"");
}

template <> int convertFromString<int>(std::string_view text);
template <> long convertFromString<long>(std::string_view text);
template <> unsigned convertFromString<unsigned>(std::string_view text);
template <> unsigned long convertFromString<unsigned long>(std::string_view text);
template <> double convertFromString<double>(std::string_view text);
template <> float convertFromString<float>(std::string_view text);
template <> bool convertFromString<bool>(std::string_view text);
template <> std::string convertFromString<std::string>(std::string_view text);

/// Shortest text that round-trips a double ("0.1", "1e-06").
std::string formatDouble(double value);

template <typename T>
std::string toStr(const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_floating_point_v<T>) {
    return formatDouble(static_cast<double>(value));
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_convertible_v<T, std::string>) {
    return std::string(value);
  } else {
    static_assert(!sizeof(T), "specialize sp::bt::toStr<T> to declare a default of this type");
  }
}

template <typename T>
std::string typeName() {
  if constexpr (std::is_same_v<T, std::string>) {
    return "std::string";
  } else {
    return demangle(typeid(T));
  }
}

}  // namespace sp::bt
