// Typed ports, declared by a node type's `static PortsList providedPorts()` (BT.CPP v4 API).
//
//   InputPort<T>(name, description)             value read with getInput<T>(name)
//   InputPort<T>(name, default_value, description)
//   OutputPort<T>(name, description)            value written with setOutput(name, value)
//   BidirectionalPort<T>(name, ...)             both
//   InputPort(name, description)                untyped (AnyTypeAllowed): any text or entry
//
// In XML a port's attribute holds either a literal ("500", checked against T at load time) or a
// blackboard reference: "{key}" (entry `key`), "{=}" (entry named like the port), "{@key}" (entry
// `key` of the root blackboard). Output ports only accept references.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "bt/string_conversion.h"

namespace sp::bt {

enum class PortDirection { INPUT, OUTPUT, INOUT };

std::string_view toStr(PortDirection direction);

/// Marker for untyped ports (BT.CPP's AnyTypeAllowed).
struct AnyTypeAllowed {};

struct PortInfo {
  PortDirection direction = PortDirection::INPUT;
  std::string type_name;                     ///< "" for AnyTypeAllowed
  std::optional<std::string> default_value;  ///< text form, as written in XML
  std::string description;
  /// Checks a literal attribute: empty string when it converts to the port's type, else why not.
  std::function<std::string(std::string_view)> check_literal;
};

using PortsList = std::map<std::string, PortInfo>;

namespace detail {

template <typename T>
PortInfo makePort(PortDirection direction, std::string_view description) {
  PortInfo info;
  info.direction = direction;
  info.description = std::string(description);
  if constexpr (!std::is_same_v<T, AnyTypeAllowed>) {
    info.type_name = typeName<T>();
    if (direction != PortDirection::OUTPUT) {
      info.check_literal = [](std::string_view text) -> std::string {
        try {
          static_cast<void>(convertFromString<T>(text));
          return {};
        } catch (const std::exception& e) {
          return e.what();
        }
      };
    }
  }
  return info;
}

}  // namespace detail

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> InputPort(std::string_view name,
                                           std::string_view description = {}) {
  return {std::string(name), detail::makePort<T>(PortDirection::INPUT, description)};
}

template <typename T = AnyTypeAllowed, typename DefaultT = T>
std::pair<std::string, PortInfo> InputPort(std::string_view name, const DefaultT& default_value,
                                           std::string_view description) {
  auto port = InputPort<T>(name, description);
  port.second.default_value = toStr(default_value);
  return port;
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> OutputPort(std::string_view name,
                                            std::string_view description = {}) {
  return {std::string(name), detail::makePort<T>(PortDirection::OUTPUT, description)};
}

template <typename T = AnyTypeAllowed>
std::pair<std::string, PortInfo> BidirectionalPort(std::string_view name,
                                                   std::string_view description = {}) {
  return {std::string(name), detail::makePort<T>(PortDirection::INOUT, description)};
}

template <typename T = AnyTypeAllowed, typename DefaultT = T>
std::pair<std::string, PortInfo> BidirectionalPort(std::string_view name,
                                                   const DefaultT& default_value,
                                                   std::string_view description) {
  auto port = BidirectionalPort<T>(name, description);
  port.second.default_value = toStr(default_value);
  return port;
}

/// "{key}" -> "key", "{=}" -> "=", "{@key}" -> "@key"; nullopt for a literal.
std::optional<std::string> blackboardPointer(std::string_view attribute_value);

/// The text of a port's XML attribute for each declared port, after defaults (PortsRemapping).
using PortsRemapping = std::map<std::string, std::string>;

}  // namespace sp::bt
