// A fresh temporary directory per test (or per suite), removed when it goes out of scope.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>

namespace sp::test {

/// temp_directory_path() / "TAG_PID_SUITE.TEST" ('/' of parameterized names as '_'), or
/// "TAG_PID" where no test is running (SetUpTestSuite): emptied and created on construction,
/// removed on destruction (errors ignored, never throws).
class TempDir {
 public:
  explicit TempDir(const std::string& tag) : path_(std::filesystem::temp_directory_path() / name(tag)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// path() / name, as a string.
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static std::string name(const std::string& tag) {
    std::string n = tag + "_" + std::to_string(::getpid());
    if (const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info()) {
      std::string test = std::string(t->test_suite_name()) + "." + t->name();
      std::replace(test.begin(), test.end(), '/', '_');
      n += "_" + test;
    }
    return n;
  }

  std::filesystem::path path_;
};

}  // namespace sp::test
