// speedpilot-core: every speedpilot command, the stack and the networks included. Users run
// `speedpilot` (main.cpp), which hands the stack's commands (stack_commands.h) to this one.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "app/cli/commands.h"
#ifdef SPEEDPILOT_HAS_NETS
#include "nets/allocator.h"
#endif

int main(int argc, char** argv) {
#ifdef SPEEDPILOT_HAS_NETS
  sp::nets::tune_allocator_for_tensors();  // before any tensor: see nets/allocator.h
#endif
  CLI::App app{"speedpilot: end-to-end speed control from one forward camera, run under a safety supervisor"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every command");
  sp::app::register_sim(app);
  sp::app::register_track(app);
  sp::app::register_track_map(app);
  sp::app::register_can(app);
  sp::app::register_demo(app);
  sp::app::register_endurance(app);
  sp::app::register_replay(app);
  sp::app::register_tree(app);
  sp::app::register_drive(app);
#ifdef SPEEDPILOT_HAS_RECORDING
  sp::app::register_record(app);
  sp::app::register_import(app);
  sp::app::register_dataset(app);
#endif
#ifdef SPEEDPILOT_HAS_NETS
  sp::app::register_train(app);
  sp::app::register_eval(app);
  sp::app::register_explain(app);
#endif
  return sp::app::run_cli(app, argc, argv);
}
