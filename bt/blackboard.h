// Blackboard: the typed key/value store that ports read and write (BT.CPP v4 semantics).
//
// Contract:
//   - set<T>(key, v) creates the entry or overwrites it. An entry's type is fixed by its first
//     non-string value; writing another type is an error (Result). A std::string written into a
//     typed entry is converted with convertFromString. Entries created from XML literals
//     (SetBlackboard, SubTree literals) hold text and take a type on the first typed write.
//   - get<T>(key) returns the value, converting text entries with convertFromString<T>, or an
//     error naming the key: missing entry, type mismatch, unconvertible text.
//   - Key "@k" names entry k of the root blackboard.
//   - A SubTree's blackboard has a parent: keys remapped with addSubtreeRemapping(internal,
//     external) share the parent's entry; with auto-remapping every key that does not start with
//     '_' is looked up (and created) in the parent under the same name.
#pragma once

#include <any>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <limits>
#include <typeindex>
#include <utility>
#include <vector>

#include "bt/expected.h"
#include "bt/string_conversion.h"

namespace sp::bt {

namespace detail {

/// The value of an arithmetic std::any as T when it is exactly representable; nullopt otherwise
/// (not a number, fraction into an integer, out of range, bool other than 0/1).
template <typename T>
std::optional<T> convertNumber(const std::any& value) {
  const auto fits = [](auto x) -> std::optional<T> {
    using S = decltype(x);
    if constexpr (std::is_same_v<T, bool>) {
      if (x == S(0) || x == S(1)) return x != S(0);
      return std::nullopt;
    } else if constexpr (std::is_floating_point_v<T>) {
      return static_cast<T>(x);
    } else if constexpr (std::is_floating_point_v<S>) {
      if (std::trunc(x) != x || x < static_cast<S>(std::numeric_limits<T>::lowest()) ||
          x >= static_cast<S>(std::numeric_limits<T>::max()) + S(1)) {
        return std::nullopt;  // a fraction, NaN or out of range
      }
      return static_cast<T>(x);
    } else {
      if (!std::in_range<T>(x)) return std::nullopt;
      return static_cast<T>(x);
    }
  };
  if (const auto* x = std::any_cast<int>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<long>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<long long>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<unsigned>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<unsigned long>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<double>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<float>(&value)) return fits(*x);
  if (const auto* x = std::any_cast<bool>(&value)) return fits(static_cast<int>(*x));
  return std::nullopt;
}

}  // namespace detail

class Blackboard {
 public:
  using Ptr = std::shared_ptr<Blackboard>;

  struct Entry {
    std::any value;
    std::type_index type = typeid(void);
    std::string type_name;
    std::function<std::string(const std::any&)> to_text;          ///< printable form
    std::function<std::any(std::string_view)> from_text;           ///< text -> typed value
    std::uint64_t sequence_id = 0;  ///< incremented by every write (WasEntryUpdated)
  };

  static Ptr create(Ptr parent = nullptr) { return Ptr(new Blackboard(std::move(parent))); }

  [[nodiscard]] const Ptr& parent() const { return parent_; }
  [[nodiscard]] Blackboard& root();

  void addSubtreeRemapping(const std::string& internal, const std::string& external);
  void enableAutoRemapping(bool enabled) { auto_remap_ = enabled; }

  /// Entry visible under `key` (local, remapped or auto-remapped), or nullptr.
  [[nodiscard]] std::shared_ptr<Entry> getEntry(const std::string& key) const;
  [[nodiscard]] bool contains(const std::string& key) const { return getEntry(key) != nullptr; }
  /// Keys stored in this blackboard itself (not the ones it forwards to its parent), sorted.
  [[nodiscard]] std::vector<std::string> localKeys() const;
  /// Printable value of an entry ("<sp::Pose2>" for types without toStr), or nullopt if missing.
  [[nodiscard]] std::optional<std::string> getAsText(const std::string& key) const;

  template <typename T>
  Result set(const std::string& key, const T& value);
  Result set(const std::string& key, const char* value) { return set(key, std::string(value)); }

  template <typename T>
  [[nodiscard]] Expected<T> get(const std::string& key) const;

  /// Removes the entry visible under `key` (here, or in the parent it is remapped to);
  /// false if there was none (BT.CPP's unset).
  bool unset(const std::string& key);

  /// Copies entry `source` (value and type) into entry `destination`; error if the source is
  /// missing or the destination already holds another type.
  Result copyEntry(const std::string& source, const std::string& destination);

 private:
  explicit Blackboard(Ptr parent) : parent_(std::move(parent)) {}
  std::shared_ptr<Entry> createEntry(const std::string& key);
  [[nodiscard]] bool forwardsToParent(const std::string& key) const;

  Ptr parent_;
  bool auto_remap_ = false;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::map<std::string, std::string> internal_to_external_;
};

template <typename T>
Result Blackboard::set(const std::string& key, const T& value) {
  const std::shared_ptr<Entry> entry = createEntry(key);
  const bool typed = entry->type != typeid(void) && entry->type != typeid(std::string);
  if constexpr (std::is_same_v<T, std::string>) {
    if (typed) {
      try {
        entry->value = entry->from_text(value);
      } catch (const std::exception& e) {
        return unexpected("blackboard entry '" + key + "' holds " + entry->type_name + ": " +
                          e.what());
      }
      ++entry->sequence_id;
      return {};
    }
  } else {
    if (typed && entry->type != typeid(T)) {
      return unexpected("blackboard entry '" + key + "' holds " + entry->type_name +
                        ", cannot store " + typeName<T>());
    }
    entry->from_text = [](std::string_view text) -> std::any { return convertFromString<T>(text); };
  }
  entry->value = value;
  entry->type = typeid(T);
  entry->type_name = typeName<T>();
  if constexpr (std::is_arithmetic_v<T> || std::is_convertible_v<T, std::string>) {
    entry->to_text = [](const std::any& v) { return toStr(std::any_cast<const T&>(v)); };
  } else {
    entry->to_text = [](const std::any&) { return "<" + typeName<T>() + ">"; };
  }
  ++entry->sequence_id;
  return {};
}

template <typename T>
Expected<T> Blackboard::get(const std::string& key) const {
  const std::shared_ptr<Entry> entry = getEntry(key);
  if (!entry || !entry->value.has_value()) {
    return unexpected("blackboard entry '" + key + "' not found");
  }
  if (const T* held = std::any_cast<T>(&entry->value)) return *held;
  if constexpr (std::is_arithmetic_v<T>) {
    // Numbers convert between arithmetic types when the value is representable (BT.CPP's Any).
    if (const auto converted = detail::convertNumber<T>(entry->value)) return *converted;
  }
  if constexpr (std::is_same_v<T, std::string>) {
    // A number read as text ("3", "0.5"): Switch compares a numeric entry with its cases.
    if (detail::convertNumber<double>(entry->value) && entry->to_text) {
      return entry->to_text(entry->value);
    }
  }
  if (const auto* text = std::any_cast<std::string>(&entry->value)) {
    try {
      return convertFromString<T>(*text);
    } catch (const std::exception& e) {
      return unexpected("blackboard entry '" + key + "': " + e.what());
    }
  }
  return unexpected("blackboard entry '" + key + "' holds " + entry->type_name + ", requested " +
                    typeName<T>());
}

}  // namespace sp::bt
