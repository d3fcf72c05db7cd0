// speedpilot_fault_matrix: runs the closed-loop fault matrix and writes docs/fault_matrix.md.
//   speedpilot_fault_matrix [--track FILE] [--seeds N] [--policy oracle|net|both] [--out FILE]
// Exit status 1 when any run failed (the table is written anyway, failures marked).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/faults/fault_matrix.h"

int main(int argc, char** argv) {
  CLI::App cli{"Closed-loop fault-injection matrix (docs/fault_matrix.md)"};
  std::string track_path = "assets/tracks/test_track.yaml";
  std::string out_path = "docs/fault_matrix.md";
  int seeds = 5;
  std::string policy = "both";
  cli.add_option("--track", track_path, "track file")->check(CLI::ExistingFile);
  cli.add_option("--seeds", seeds, "seeds per case")->check(CLI::Range(1, 100));
  cli.add_option("--out", out_path, "markdown file to write ('-' for stdout)");
  cli.add_option("--policy", policy, "perception: oracle, net (shipped models) or both")
      ->check(CLI::IsMember({"oracle", "net", "both"}));
  CLI11_PARSE(cli, argc, argv);
  try {
    const sp::sim::Track track = sp::sim::Track::load(track_path);
    std::ostringstream md;
    sp::app::write_fault_matrix_header(md, seeds);
    int failed = 0;
    for (const char* p : {"oracle", "net"}) {
      if (policy != "both" && policy != p) continue;
      sp::app::FaultRunOptions options;
      options.run.policy = p;
      std::cerr << "fault matrix: " << p << " perception, " << seeds << " seeds per case\n";
      const auto matrix = sp::app::run_fault_matrix(track, seeds, options);
      sp::app::write_fault_matrix_section(
          md, std::string("Perception: ") + (std::string(p) == "net" ? "shipped networks" : "privileged oracle"),
          matrix);
      for (const auto& s : matrix) failed += static_cast<int>(s.runs.size()) - s.passed();
    }
    if (out_path == "-") {
      std::cout << md.str();
    } else {
      std::ofstream out(out_path);
      if (!out) throw std::runtime_error("cannot write " + out_path);
      out << md.str();
    }
    std::cerr << (failed == 0 ? "all runs passed" : std::to_string(failed) + " run(s) failed")
              << "\n";
    return failed == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "speedpilot_fault_matrix: " << e.what() << "\n";
    return 2;
  }
}
