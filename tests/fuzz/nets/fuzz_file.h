// The nets loaders read files by path (as the commands do), so each fuzz input is written to a
// per-process temporary file first. Refusals (DatasetError / ModelError) are the expected
// outcome of a bad input; any other exception, a crash or a sanitizer report is a finding.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace sp::fuzz {

inline const std::string& input_path(const char* name) {
  static const std::string path = "/tmp/" + std::string(name) + "." + std::to_string(::getpid());
  return path;
}

inline const std::string& write_input(const char* name, const std::uint8_t* data, std::size_t size) {
  const std::string& path = input_path(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  return path;
}

}  // namespace sp::fuzz
