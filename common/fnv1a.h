// 64-bit FNV-1a (Fowler–Noll–Vo), the project's one non-cryptographic hash: frame content
// hashes for the frozen-camera watchdog, world-state hashes of the determinism tests, stable
// ids of datasets and seeds derived from names. Offset basis 14695981039346656037 and prime
// 1099511628211, as the reference defines them (http://www.isthe.com/chongo/tech/comp/fnv/).
//
// Contract: add() folds bytes in order; the value depends only on the bytes, never on the
// platform's endianness for add_bytes / add(string_view) (integers are folded little-endian).
#pragma once

#include <cstddef>
#include <cstdint>
#include <bit>
#include <cstring>
#include <string_view>
#include <type_traits>
#include <utility>

namespace sp {

class Fnv1a {
 public:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
  static constexpr std::uint64_t kPrime = 1099511628211ull;

  constexpr Fnv1a& add_bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * kPrime;
    return *this;
  }
  constexpr Fnv1a& add(std::string_view s) {
    for (char c : s) h_ = (h_ ^ static_cast<unsigned char>(c)) * kPrime;
    return *this;
  }
  /// An integer or floating value, folded byte by byte, least significant first.
  template <typename T>
    requires std::is_arithmetic_v<T>
  Fnv1a& add_value(T v) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    return add_bytes(b, sizeof(T));
  }
  [[nodiscard]] constexpr std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = kOffsetBasis;
};

[[nodiscard]] constexpr std::uint64_t fnv1a(std::string_view s) { return Fnv1a{}.add(s).value(); }

}  // namespace sp
