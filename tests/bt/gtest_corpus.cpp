// BehaviorTree.CPP's own trees (tests/data/trees/btcpp, see tests/data/README.md) loaded as
// `speedpilot tree check` loads them; each file's outcome ("ok" or the exact LoadError) is pinned
// in tests/data/trees/btcpp_expected.txt. Most refusals are nodes BT.CPP's tests register in C++
// (unknown here) or trees BT.CPP's tests expect to fail. Regenerate after a deliberate change:
//   SP_UPDATE_TREE_CORPUS=1 build/bin/bt_tests --gtest_filter='BtCorpus.*'
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

const std::string kCorpus = "tests/data/trees/btcpp";
const std::string kExpected = "tests/data/trees/btcpp_expected.txt";

std::string outcome(const std::string& path) {
  SimClock clock;
  BehaviorTreeFactory factory(clock);
  try {
    factory.registerBehaviorTreeFromFile(path);
    static_cast<void>(factory.createMainTree());
    return "ok";
  } catch (const LoadError& e) {
    return e.what();
  }
}

TEST(BtCorpus, EveryTreeLoadsOrFailsAsPinned) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kCorpus)) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml") {
      files.push_back(entry.path().generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 300u);
  std::vector<std::string> actual;
  int loaded = 0;
  for (const std::string& file : files) {
    const std::string result = outcome(file);
    loaded += result == "ok" ? 1 : 0;
    actual.push_back(file + " => " + result);
  }
  if (std::getenv("SP_UPDATE_TREE_CORPUS") != nullptr) {
    std::ofstream out(kExpected);
    for (const std::string& line : actual) out << line << "\n";
  }
  std::ifstream in(kExpected);
  std::vector<std::string> expected;
  for (std::string line; std::getline(in, line);) expected.push_back(line);
  ASSERT_EQ(expected.size(), actual.size());
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_EQ(actual[i], expected[i]);
  RecordProperty("loaded", loaded);
  std::printf("[corpus] %d of %zu BehaviorTree.CPP trees load\n", loaded, files.size());
}

}  // namespace
}  // namespace sp::bt::test
