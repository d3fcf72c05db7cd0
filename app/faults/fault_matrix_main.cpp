// speedpilot_fault_matrix: runs the closed-loop fault matrix and writes docs/fault_matrix.md.
//   speedpilot_fault_matrix [--track FILE] [--seeds N] [--out FILE]
// Exit status 1 when any run failed (the table is written anyway, failures marked).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "app/faults/fault_matrix.h"

int main(int argc, char** argv) {
  CLI::App cli{"Closed-loop fault-injection matrix (docs/fault_matrix.md)"};
  std::string track_path = "assets/tracks/test_track.yaml";
  std::string out_path = "docs/fault_matrix.md";
  int seeds = 5;
  cli.add_option("--track", track_path, "track file")->check(CLI::ExistingFile);
  cli.add_option("--seeds", seeds, "seeds per case")->check(CLI::Range(1, 100));
  cli.add_option("--out", out_path, "markdown file to write ('-' for stdout)");
  CLI11_PARSE(cli, argc, argv);
  try {
    const sp::sim::Track track = sp::sim::Track::load(track_path);
    const auto matrix = sp::app::run_fault_matrix(track, seeds);
    if (out_path == "-") {
      sp::app::write_fault_matrix_markdown(std::cout, matrix, seeds);
    } else {
      std::ofstream out(out_path);
      if (!out) throw std::runtime_error("cannot write " + out_path);
      sp::app::write_fault_matrix_markdown(out, matrix, seeds);
    }
    int failed = 0;
    for (const auto& s : matrix) failed += static_cast<int>(s.runs.size()) - s.passed();
    std::cerr << (failed == 0 ? "all runs passed" : std::to_string(failed) + " run(s) failed")
              << "\n";
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "speedpilot_fault_matrix: " << e.what() << "\n";
    return 2;
  }
}
