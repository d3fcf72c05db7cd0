// Load-time error for controller data files (gain YAML, fuzzy rule base FLL).
//
// Contract: thrown only while loading or validating configuration, never from a control step.
// what() reads "<file>:<line>: <reason>" (line omitted when the problem has no single line,
// e.g. a missing section), so an operator can jump straight to the offending line.
#pragma once

#include <stdexcept>
#include <string>

namespace sp::ctl {

class LoadError : public std::runtime_error {
 public:
  /// line is 1-based; 0 means "no specific line".
  LoadError(std::string file, int line, std::string reason)
      : std::runtime_error(format(file, line, reason)),
        file_(std::move(file)),
        line_(line),
        reason_(std::move(reason)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& reason) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + reason : file + ": " + reason;
  }

  std::string file_;
  int line_;
  std::string reason_;
};

}  // namespace sp::ctl
