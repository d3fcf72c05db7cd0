#include "nets/dataset/json_doc.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/types.h"

namespace sp::data {

using nlohmann::json;

std::string field_name(const std::string& ptr) {
  std::string out;
  std::size_t i = 0;
  while (i < ptr.size()) {
    const std::size_t next = ptr.find('/', i + 1);
    const std::string part = ptr.substr(i + 1, next == std::string::npos ? std::string::npos : next - i - 1);
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); });
    if (index) out += "[" + part + "]";
    else out += (out.empty() ? "" : ".") + part;
    if (next == std::string::npos) break;
    i = next;
  }
  return out.empty() ? "(root)" : out;
}

JsonDoc JsonDoc::load(const std::string& path, std::size_t max_bytes, int max_depth) {
  return parse(path, read_text_bounded(path, max_bytes), max_depth);
}

JsonDoc JsonDoc::parse(std::string path, std::string text, int max_depth) {
  JsonDoc d;
  d.path_ = std::move(path);
  d.text_ = std::move(text);
  const JsonScan scan = json_scan(d.text_, max_depth);
  if (scan.too_deep_at != std::string_view::npos)
    throw DatasetError(d.path_, line_of(d.text_, scan.too_deep_at),
                       "JSON nested deeper than " + std::to_string(max_depth) + " levels (refused)");
  try {
    d.root_ = json::parse(d.text_);
  } catch (const json::parse_error& e) {
    throw DatasetError(d.path_, line_of(d.text_, e.byte), "corrupt JSON: " + clip(e.what(), 160));
  } catch (const json::exception& e) {
    // out_of_range 406 (a number that overflows a double, e.g. 1e400) carries no position:
    // the line of the token it quotes.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    const std::size_t at = open != std::string::npos && close > open
                               ? d.text_.find(what.substr(open + 1, close - open - 1))
                               : std::string::npos;
    throw DatasetError(d.path_, at == std::string::npos ? 0 : line_of(d.text_, at), "corrupt JSON: " + clip(what, 160));
  }
  return d;
}

void JsonDoc::fail(const std::string& ptr, const std::string& reason) const {
  const int line = json_scan(text_, 1 << 30, ptr).pointer_line;
  throw DatasetError(path_, line, field_name(ptr) + ": " + reason);
}

bool JsonDoc::has(const std::string& ptr) const {
  try {
    return root_.contains(json::json_pointer(ptr));
  } catch (const json::exception&) {
    return false;  // a pointer through a scalar or an array with a non-numeric step
  }
}

const json& JsonDoc::get(const std::string& ptr) const {
  if (!has(ptr)) fail(ptr, "missing field");
  return root_.at(json::json_pointer(ptr));
}

std::int64_t JsonDoc::integer(const std::string& ptr, std::int64_t lo, std::int64_t hi) const {
  const json& v = get(ptr);
  std::int64_t x = 0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) fail(ptr, clip(v.dump()) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    x = static_cast<std::int64_t>(u);
  } else if (v.is_number_integer()) {
    x = v.get<std::int64_t>();
  } else if (v.is_number_float()) {
    fail(ptr, clip(v.dump()) + " is not an integer");
  } else {
    fail(ptr, "expected an integer, found " + std::string(v.type_name()));
  }
  if (x < lo || x > hi)
    fail(ptr, std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return x;
}

std::uint64_t JsonDoc::uinteger(const std::string& ptr) const {
  const json& v = get(ptr);
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  if (v.is_number_integer()) fail(ptr, clip(v.dump()) + " must be >= 0");
  fail(ptr, v.is_number_float() ? clip(v.dump()) + " is not an integer" : "expected an integer, found " + std::string(v.type_name()));
}

double JsonDoc::number(const std::string& ptr, double lo, double hi) const {
  const json& v = get(ptr);
  if (!v.is_number()) fail(ptr, "expected a number, found " + std::string(v.type_name()));
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) {
    char range[96];
    std::snprintf(range, sizeof range, " is out of range [%g, %g]", lo, hi);
    fail(ptr, clip(v.dump()) + range);
  }
  return x;
}

std::string JsonDoc::string(const std::string& ptr, std::size_t max_len) const {
  const json& v = get(ptr);
  if (!v.is_string()) fail(ptr, "expected a string, found " + std::string(v.type_name()));
  const auto& s = v.get_ref<const std::string&>();
  if (s.size() > max_len)
    fail(ptr, "'" + clip(s) + "' is longer than " + std::to_string(max_len) + " characters");
  return s;
}

bool JsonDoc::boolean(const std::string& ptr) const {
  const json& v = get(ptr);
  if (!v.is_boolean()) fail(ptr, "expected true or false, found " + std::string(v.type_name()));
  return v.get<bool>();
}

std::size_t JsonDoc::array(const std::string& ptr, std::size_t max_size) const {
  const json& v = get(ptr);
  if (!v.is_array()) fail(ptr, "expected an array, found " + std::string(v.type_name()));
  if (v.size() > max_size)
    fail(ptr, std::to_string(v.size()) + " elements, at most " + std::to_string(max_size) + " allowed");
  return v.size();
}

const json& JsonDoc::object(const std::string& ptr) const {
  const json& v = get(ptr);
  if (!v.is_object()) fail(ptr, "expected an object, found " + std::string(v.type_name()));
  return v;
}

std::string JsonDoc::opt_string(const std::string& ptr, std::size_t max_len, std::string fallback) const {
  return has(ptr) ? string(ptr, max_len) : std::move(fallback);
}

std::uint64_t JsonDoc::opt_uinteger(const std::string& ptr, std::uint64_t fallback) const {
  return has(ptr) ? uinteger(ptr) : fallback;
}

}  // namespace sp::data
