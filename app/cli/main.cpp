// speedpilot: camera-based end-to-end speed control under a safety supervisor.
//
// The front end: the file tools (track check / generate / reverse, can, tree) run here; every
// command of the stack and the networks (stack_commands.h) and `track map` is handed to
// speedpilot-core in the same folder with the same arguments (execv: same process, so signals
// and the exit status are the core's), as is --help-all. `speedpilot --help` lists both.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/cli/commands.h"
#include "app/cli/stack_commands.h"

namespace {

/// execv's speedpilot-core next to this executable; returns only on failure.
int hand_to_core(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path core = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "speedpilot-core";
  const std::string path = core.string();
  argv[0] = const_cast<char*>(path.c_str());
  ::execv(path.c_str(), argv);
  std::fprintf(stderr, "speedpilot: error: cannot run %s: %s\n", path.c_str(), std::strerror(errno));
  return 2;
}

bool is_stack_command(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string_view arg = argv[1];
  if (arg == "--help-all") return true;
  if (arg == "track" && argc > 2 && std::string_view(argv[2]) == sp::app::kStackTrackMap.name) return true;
  for (const auto& c : sp::app::kStackCommands)
    if (c.name == arg) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (is_stack_command(argc, argv)) return hand_to_core(argv);
  CLI::App app{"speedpilot: end-to-end speed control from one forward camera, run under a safety supervisor"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every command");
  sp::app::register_track(app);
  app.get_subcommand("track")
      ->add_subcommand(std::string(sp::app::kStackTrackMap.name), std::string(sp::app::kStackTrackMap.help))
      ->allow_extras();
  sp::app::register_can(app);
  sp::app::register_tree(app);
  // Listed in the help; never parsed here (main hands them over before parsing).
  for (const auto& c : sp::app::kStackCommands)
    app.add_subcommand(std::string(c.name), std::string(c.help))->allow_extras()->group("Stack and networks (speedpilot-core)");
  return sp::app::run_cli(app, argc, argv);
}
