// The one exception type for DBC load errors: names the file, the line and the reason, so the
// user can fix the file ("file:line: reason"). Thrown at load time only, never while decoding.
//
// A load reports every error of the file in one run: the exception then carries them all
// (issues()), what() lists them one per line, and file()/line()/reason() are the first one's.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sp::can {

/// At most this many errors are collected from one file (a hostile file could make millions).
inline constexpr std::size_t kMaxDbcErrors = 1000;

struct DbcIssue {
  int line = 0;
  std::string reason;
};

class DbcError : public std::runtime_error {
 public:
  DbcError(std::string file, int line, std::string reason)
      : DbcError(file, std::vector<DbcIssue>{{line, std::move(reason)}}) {}

  /// `issues` must not be empty.
  DbcError(std::string file, std::vector<DbcIssue> issues)
      : std::runtime_error(join(file, issues)),
        file_(std::move(file)),
        line_(issues.front().line),
        reason_(issues.front().reason),
        issues_(std::move(issues)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] const std::vector<DbcIssue>& issues() const { return issues_; }

 private:
  static std::string join(const std::string& file, const std::vector<DbcIssue>& issues) {
    std::string s;
    for (std::size_t i = 0; i < issues.size(); ++i) {
      if (i) s.push_back('\n');
      s += file + ":" + std::to_string(issues[i].line) + ": " + issues[i].reason;
    }
    return s;
  }

  std::string file_;
  int line_;
  std::string reason_;
  std::vector<DbcIssue> issues_;
};

}  // namespace sp::can
