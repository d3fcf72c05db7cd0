#include "nets/dataset/types.h"

#include <cstdio>

namespace sp::data {
namespace {

std::string format_error(const std::string& file, int line, const std::string& reason) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " + reason : file + ": " + reason;
}

}  // namespace

DatasetError::DatasetError(std::string file, int line, std::string reason)
    : std::runtime_error(format_error(file, line, reason)),
      file_(std::move(file)),
      line_(line),
      reason_(std::move(reason)) {}

std::string sequence_name(std::size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "seq_%06zu", index);
  return buf;
}

}  // namespace sp::data
