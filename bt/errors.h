// Exceptions of the behavior-tree core.
//
//   LoadError     a tree or model file is wrong (thrown by the factory at load / createTree time);
//                 what() reads "FILE:LINE: TREE/NODE/PATH: reason", the form `tree check` prints.
//   RuntimeError  a tick could not proceed (e.g. a built-in node's input port missing on the
//                 blackboard); thrown out of Tree::tickOnce() so the caller reports it upward.
//   LogicError    a programming error in a node (a tick returned IDLE, an unregistered type).
#pragma once

#include <stdexcept>
#include <string>

namespace sp::bt {

class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, int line, std::string node_path, std::string reason)
      : std::runtime_error(format(file, line, node_path, reason)),
        file_(std::move(file)),
        line_(line),
        node_path_(std::move(node_path)),
        reason_(std::move(reason)) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }  ///< 1-based XML line, 0 when unknown
  [[nodiscard]] const std::string& nodePath() const { return node_path_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& path,
                            const std::string& reason);

  std::string file_;
  int line_;
  std::string node_path_;
  std::string reason_;
};

}  // namespace sp::bt
