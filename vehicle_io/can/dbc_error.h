// The one exception type for DBC load errors: names the file, the line and the reason, so the
// user can fix the file ("file:line: reason"). Thrown at load time only, never while decoding.
#pragma once

#include <stdexcept>
#include <string>

namespace sp::can {

class DbcError : public std::runtime_error {
 public:
  DbcError(std::string file, int line, std::string reason)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + reason),
        file_(std::move(file)),
        line_(line),
        reason_(std::move(reason)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace sp::can
