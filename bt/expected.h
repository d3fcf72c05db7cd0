// Expected<T>: a value or an error string, the runtime result type of the behavior-tree core
// (BT.CPP's `Expected<T>` / `Result`). Runtime problems such as a missing blackboard entry are
// returned, not thrown, so a node decides how to report them (STYLE.md item 11).
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace sp::bt {

/// Tag carrying the error text of an unsuccessful Expected.
struct Unexpected {
  std::string error;
};

inline Unexpected unexpected(std::string message) { return Unexpected{std::move(message)}; }

template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : storage_(std::move(value)) {}                    // NOLINT: implicit by design
  Expected(Unexpected error) : storage_(std::move(error)) {}           // NOLINT: implicit by design

  [[nodiscard]] bool has_value() const { return storage_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  [[nodiscard]] const T& value() const& {
    assert(has_value() && "Expected::value() on an error");
    return std::get<0>(storage_);
  }
  [[nodiscard]] T&& value() && {
    assert(has_value() && "Expected::value() on an error");
    return std::get<0>(std::move(storage_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  [[nodiscard]] T value_or(T fallback) const { return has_value() ? value() : fallback; }

  [[nodiscard]] const std::string& error() const {
    assert(!has_value() && "Expected::error() on a value");
    return std::get<1>(storage_).error;
  }

 private:
  std::variant<T, Unexpected> storage_;
};

/// Success or an error string (BT.CPP's `Result`).
class [[nodiscard]] Result {
 public:
  Result() = default;
  Result(Unexpected error) : ok_(false), error_(std::move(error.error)) {}  // NOLINT: implicit
  [[nodiscard]] bool has_value() const { return ok_; }
  explicit operator bool() const { return ok_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  bool ok_ = true;
  std::string error_;
};

}  // namespace sp::bt
