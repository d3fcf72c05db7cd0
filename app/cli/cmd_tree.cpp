// `speedpilot tree check FILE`: load a tree with the stack's node registry, print its nodes and
// ports, or the load error with its XML line (exit 1).
#include <cstdio>

#include "bt/behavior_tree.h"
#include "bt/introspection.h"
#include "app/cli/commands.h"
#include "runtime/loop_nodes.h"
#include "common/clock.h"

namespace sp::app {
namespace {

int check_tree(const std::string& file) {
  SimClock clock;
  bt::BehaviorTreeFactory factory(clock);
  rt::register_loop_node_models(factory);
  try {
    factory.registerBehaviorTreeFromFile(file);
    const bt::Tree tree = factory.createMainTree();
    std::printf("%s: ok (%zu trees, main '%s')\n", file.c_str(), factory.registeredBehaviorTrees().size(),
                factory.mainTreeToExecute().c_str());
    std::printf("%s", bt::describe(tree).c_str());
  } catch (const bt::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

void register_tree(CLI::App& app) {
  CLI::App* tree = app.add_subcommand("tree", "Behavior-tree files");
  tree->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  CLI::App* check = tree->add_subcommand("check", "Load a tree with speedpilot's nodes; print nodes and ports or the error");
  check->add_option("FILE", *file, "Tree XML (BTCPP_format 4)")->required();
  check->callback([file] {
    const int rc = check_tree(*file);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sp::app
