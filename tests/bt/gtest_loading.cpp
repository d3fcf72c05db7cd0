// Loading files: <BehaviorTree> without ID, picking the main tree, file names in every error,
// and the <include> reproducers of issue 15 (a file including itself, two including each other,
// /dev/zero), each refused fast with FILE:LINE. Run from the source root (ctest does).
#include <filesystem>
#include <fstream>

#include "bt_test_support.h"

namespace sp::bt::test {
namespace {

const std::string kDir = "tests/data/trees/regressions/";

using BtLoading = BtFixture;

LoadError fileError(BehaviorTreeFactory& factory, const std::string& path) {
  try {
    factory.registerBehaviorTreeFromFile(path);
    static_cast<void>(factory.createMainTree());
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "no LoadError for " << path;
  return LoadError("", 0, "", "");
}

TEST_F(BtLoading, BehaviorTreeWithoutIdIsTheMainTree) {
  Tree tree = load(R"(<root BTCPP_format="4"><BehaviorTree><AlwaysSuccess/></BehaviorTree></root>)");
  EXPECT_EQ(tree.subtrees().front().tree_id, "BehaviorTree_0");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtLoading, BehaviorTreeWithoutIdNeedsToBeAlone) {
  try {
    load(R"(<root BTCPP_format="4">
  <BehaviorTree><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree></root>)");
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "<text>:2: <BehaviorTree> needs an ID attribute (the file holds 2 trees)");
  }
}

TEST_F(BtLoading, NoMainTreeErrorNamesTheFileAndTheTrees) {
  const LoadError e = fileError(factory, kDir + "two_trees_no_main.xml");
  EXPECT_EQ(std::string(e.what()),
            kDir + "two_trees_no_main.xml: no main_tree_to_execute attribute and 2 trees registered "
                   "(First, Second): name the tree to create (tree check --main ID)");
}

TEST_F(BtLoading, SetMainTreePicksOneOrNamesTheKnownOnes) {
  factory.registerBehaviorTreeFromFile(kDir + "two_trees_no_main.xml");
  factory.setMainTreeToExecute("Second");
  EXPECT_EQ(factory.createMainTree().tickOnce(), NodeStatus::FAILURE);
  try {
    factory.setMainTreeToExecute("Third");
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), kDir + "two_trees_no_main.xml: no BehaviorTree with ID 'Third' "
                                            "(registered: First, Second)");
  }
}

TEST_F(BtLoading, RegressionIncludeSelfIsACycleNotACrash) {
  const LoadError e = fileError(factory, kDir + "include_self.xml");
  EXPECT_EQ(e.file(), kDir + "include_self.xml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("include cycle: "), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("include_self.xml -> "), std::string::npos) << e.what();
}

TEST_F(BtLoading, RegressionTwoFilesIncludingEachOtherIsACycle) {
  const LoadError e = fileError(factory, kDir + "include_cycle_a.xml");
  EXPECT_EQ(e.file(), kDir + "include_cycle_b.xml");  // the include that closes the loop
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(e.reason().find("include_cycle_a.xml -> "), std::string::npos) << e.what();
  EXPECT_NE(e.reason().find("include_cycle_b.xml -> "), std::string::npos) << e.what();
}

TEST_F(BtLoading, RegressionIncludeDevZeroIsRefusedBeforeReading) {
  const LoadError e = fileError(factory, kDir + "include_dev_zero.xml");
  EXPECT_EQ(std::string(e.what()),
            kDir + "include_dev_zero.xml:2: <include path=\"/dev/zero\">: not a regular file (a tree "
                   "must be a file of at most 8388608 bytes)");
}

TEST_F(BtLoading, OversizedFileIsRefusedBeforeReading) {
  const std::string path = (std::filesystem::temp_directory_path() / "sp_bt_oversized.xml").string();
  {
    std::ofstream out(path);
    out << "<root BTCPP_format=\"4\">";
    out.seekp(static_cast<std::streamoff>(kMaxTreeFileBytes) + 10);
    out << "</root>";
  }
  const LoadError e = fileError(factory, path);
  EXPECT_NE(e.reason().find("more than the 8388608 a tree file may have"), std::string::npos) << e.what();
  std::filesystem::remove(path);
}

TEST_F(BtLoading, MissingIncludeNamesTheIncludingLine) {
  try {
    factory.registerBehaviorTreeFromText(R"(<root BTCPP_format="4">
  <include path="/nonexistent/tree.xml"/></root>)");
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()),
              "<text>:2: <include path=\"/nonexistent/tree.xml\">: cannot open the file (it does not exist)");
  }
}

TEST_F(BtLoading, DiamondIncludesReadTheSharedFileOnce) {
  factory.registerBehaviorTreeFromFile(kDir + "include_diamond.xml");
  EXPECT_EQ(factory.registeredBehaviorTrees().size(), 4u);
  EXPECT_EQ(factory.mainTreeToExecute(), "Top");  // an included file's main does not override
  EXPECT_EQ(factory.createMainTree().tickOnce(), NodeStatus::SUCCESS);
}

TEST_F(BtLoading, DeepXmlNestingIsRefused) {
  std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="T">)";
  for (int i = 0; i < 150; ++i) xml += "<Inverter>";
  xml += "<AlwaysSuccess/>";
  for (int i = 0; i < 150; ++i) xml += "</Inverter>";
  xml += "</BehaviorTree></root>";
  try {
    factory.registerBehaviorTreeFromText(xml);
    ADD_FAILURE() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(e.reason().find("XML_ELEMENT_DEPTH_EXCEEDED"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sp::bt::test
