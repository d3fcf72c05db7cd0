// JsonDoc: a JSON file read under bounds, with checked field access that names the field and
// its line. Shared by the dataset files (dataset.json, sequence.json) and the model card, so
// every JSON loader refuses the same way: `FILE:LINE: field: reason`. Torch-free.
//
// Contract:
//  - load() reads at most max_bytes, pre-scans the nesting depth (json_scan) before parsing, and
//    throws DatasetError(path, line, reason) for a missing or oversized file, nesting deeper than
//    max_depth, or a syntax error (nlohmann's message with its token clipped).
//  - The accessors take a JSON pointer ("/net/convs/3/out_channels") and throw
//    DatasetError(path, line of that value, "net.convs[3].out_channels: reason") for a missing
//    field, a wrong type, an integer outside [lo, hi] (a float is never silently truncated), a
//    non-finite or out-of-range number, an over-long string or array. opt_* return the fallback
//    when the field is absent (but still refuse a present, bad one).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace sp::data {

class JsonDoc {
 public:
  static JsonDoc load(const std::string& path, std::size_t max_bytes, int max_depth);
  /// From text already in memory (`path` names it in messages).
  static JsonDoc parse(std::string path, std::string text, int max_depth);

  [[nodiscard]] const nlohmann::json& root() const { return root_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] bool has(const std::string& ptr) const;

  [[nodiscard]] std::int64_t integer(const std::string& ptr, std::int64_t lo, std::int64_t hi) const;
  [[nodiscard]] std::uint64_t uinteger(const std::string& ptr) const;
  [[nodiscard]] double number(const std::string& ptr, double lo, double hi) const;
  [[nodiscard]] std::string string(const std::string& ptr, std::size_t max_len) const;
  [[nodiscard]] bool boolean(const std::string& ptr) const;
  /// The value there must be an array of at most max_size elements; returns its size.
  [[nodiscard]] std::size_t array(const std::string& ptr, std::size_t max_size) const;
  [[nodiscard]] const nlohmann::json& object(const std::string& ptr) const;

  [[nodiscard]] std::string opt_string(const std::string& ptr, std::size_t max_len, std::string fallback) const;
  [[nodiscard]] std::uint64_t opt_uinteger(const std::string& ptr, std::uint64_t fallback) const;

  /// Throws DatasetError(path, line of ptr, "field: reason").
  [[noreturn]] void fail(const std::string& ptr, const std::string& reason) const;

 private:
  const nlohmann::json& get(const std::string& ptr) const;
  std::string path_, text_;
  nlohmann::json root_;
};

/// "/net/convs/3/out_channels" -> "net.convs[3].out_channels".
std::string field_name(const std::string& ptr);

}  // namespace sp::data
