// The speedpilot command line: each sub-command lives in its own cmd_<name>.cpp and registers
// itself here. Commands are wiring only: the work is done by the libraries.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace sp::app {

void register_sim(CLI::App& app);
void register_track(CLI::App& app);      // check, generate, reverse
void register_track_map(CLI::App& app);  // track map (after register_track; speedpilot-core only)
void register_can(CLI::App& app);
void register_record(CLI::App& app);   // needs SPEEDPILOT_HAS_RECORDING
void register_import(CLI::App& app);   // needs SPEEDPILOT_HAS_RECORDING
void register_dataset(CLI::App& app);  // needs SPEEDPILOT_HAS_RECORDING
void register_train(CLI::App& app);    // needs SPEEDPILOT_HAS_NETS
void register_eval(CLI::App& app);     // needs SPEEDPILOT_HAS_NETS
void register_explain(CLI::App& app);  // needs SPEEDPILOT_HAS_NETS
void register_demo(CLI::App& app);
void register_endurance(CLI::App& app);
void register_replay(CLI::App& app);
void register_tree(CLI::App& app);
void register_drive(CLI::App& app);    // drive + car-sim

/// Parses and runs: exit status 0, CLI11's for a usage error, 2 (message "speedpilot: error:
/// ...") for an exception from a command.
int run_cli(CLI::App& app, int argc, char** argv);

/// Repository-relative default asset paths, resolved against SPEEDPILOT_ROOT or the
/// executable's location so that `build/bin/speedpilot` works from any directory.
std::string asset_path(const std::string& relative);

}  // namespace sp::app
