// `speedpilot tree ...`: behavior-tree files, with the stack's node registry (no stack built).
//   tree check FILE [--main ID]  load a tree, print its nodes and ports, or the load error with
//                                its FILE:LINE (exit 1); --main picks the tree to build.
//   tree model [FILE]            the TreeNodesModel of every registered node (built-ins and the
//                                stack's nodes: Groot2's palette); with FILE, also a SubTree
//                                model (remapped ports) for each of its trees.
//   tree write FILE [--main ID]  the loaded trees written back as one document (includes
//                                flattened, SubTree models added): what Groot2 needs to edit it.
#include <cstdio>

#include "app/cli/commands.h"
#include "bt/behavior_tree.h"
#include "bt/introspection.h"
#include "bt/tree_xml_writer.h"
#include "runtime/loop_nodes.h"
#include "common/clock.h"

namespace sp::app {
namespace {

struct TreeOptions {
  std::string file;
  std::string main_tree;
};

void printWarnings(const bt::BehaviorTreeFactory& factory) {
  for (const std::string& warning : factory.warnings()) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
}

int check_tree(const TreeOptions& options) {
  SimClock clock;
  bt::BehaviorTreeFactory factory(clock);
  rt::register_loop_node_models(factory);
  try {
    factory.registerBehaviorTreeFromFile(options.file);
    printWarnings(factory);
    if (!options.main_tree.empty()) factory.setMainTreeToExecute(options.main_tree);
    const bt::Tree tree = factory.createMainTree();
    std::printf("%s: ok (%zu trees, main '%s')\n", options.file.c_str(),
                factory.registeredBehaviorTrees().size(), tree.subtrees().front().tree_id.c_str());
    std::printf("%s", bt::describe(tree).c_str());
  } catch (const bt::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}

int print_model(const TreeOptions& options) {
  SimClock clock;
  bt::BehaviorTreeFactory factory(clock);
  rt::register_loop_node_models(factory);
  try {
    if (!options.file.empty()) {
      factory.registerBehaviorTreeFromFile(options.file);
      printWarnings(factory);
    }
  } catch (const bt::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  std::printf("%s", bt::writeTreeNodesModelXML(factory, true, true).c_str());
  return 0;
}

int write_tree(const TreeOptions& options) {
  SimClock clock;
  bt::BehaviorTreeFactory factory(clock);
  rt::register_loop_node_models(factory);
  try {
    factory.registerBehaviorTreeFromFile(options.file);
    printWarnings(factory);
    if (!options.main_tree.empty()) factory.setMainTreeToExecute(options.main_tree);
    static_cast<void>(factory.createMainTree());  // the written document must build
  } catch (const bt::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  std::printf("%s", bt::writeTreeXML(factory).c_str());
  return 0;
}

void add_command(CLI::App* tree, const char* name, const char* help, bool file_required,
                 bool has_main, int (*run)(const TreeOptions&)) {
  auto options = std::make_shared<TreeOptions>();
  CLI::App* command = tree->add_subcommand(name, help);
  CLI::Option* file = command->add_option("FILE", options->file, "Tree XML (BTCPP_format 4)");
  if (file_required) file->required();
  if (has_main) {
    command->add_option("--main", options->main_tree,
                        "ID of the tree to build (default: main_tree_to_execute, or the only tree)");
  }
  command->callback([options, run] {
    const int rc = run(*options);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace

void register_tree(CLI::App& app) {
  CLI::App* tree = app.add_subcommand("tree", "Behavior-tree files");
  tree->require_subcommand(1);
  add_command(tree, "check", "Load a tree with speedpilot's nodes; print nodes and ports or the error",
              true, true, check_tree);
  add_command(tree, "model",
              "Print the TreeNodesModel of every registered node (Groot2's palette); with FILE, "
              "also its SubTree models",
              false, false, print_model);
  add_command(tree, "write",
              "Print the loaded trees as one document with their node and SubTree models", true,
              true, write_tree);
}

}  // namespace sp::app
