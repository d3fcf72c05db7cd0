// speedpilot_fault_matrix: runs the closed-loop fault matrix and the lateral-fault matrix and
// writes docs/fault_matrix.md.
//   speedpilot_fault_matrix [--track FILE] [--seeds N] [--policy oracle|net|both]
//                           [--lateral-track FILE]... [--lateral-seeds N] [--out FILE]
//                           [--case NAME] [--lateral-case NAME] [--seed N] [--trace FILE]
// --seeds 0 skips the fault matrix (lateral cases only); --case / --lateral-case / --seed run one
// case or seed only; --trace writes the per-tick CSV of every run (a "# [track, ]case, seed" line
// before each, app/faults/run_trace.h), to see why one failed.
// Exit status 1 when any run failed (the table is written anyway, failures marked).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include "app/faults/fault_matrix.h"
#include "app/faults/lateral_fault.h"

int main(int argc, char** argv) {
  CLI::App cli{"Closed-loop fault-injection matrix (docs/fault_matrix.md)"};
  std::string track_path = "assets/tracks/test_track.yaml";
  std::string out_path = "docs/fault_matrix.md";
  int seeds = 5;
  std::string policy = "both";
  cli.add_option("--track", track_path, "track file")->check(CLI::ExistingFile);
  cli.add_option("--seeds", seeds, "seeds per case (0: skip the fault matrix)")->check(CLI::Range(0, 100));
  cli.add_option("--out", out_path, "markdown file to write ('-' for stdout)");
  cli.add_option("--policy", policy, "perception: oracle, net (shipped models) or both")
      ->check(CLI::IsMember({"oracle", "net", "both"}));
  std::vector<std::string> lateral_tracks;
  int lateral_seeds = 2;
  cli.add_option("--lateral-track", lateral_tracks,
                 "tracks of the lateral-fault matrix (default: --track and assets/tracks/heldout/gen_9001.yaml, "
                 "gen_9002.yaml when present)")
      ->check(CLI::ExistingFile);
  cli.add_option("--lateral-seeds", lateral_seeds, "seeds per lateral case and track (0: skip)")
      ->check(CLI::Range(0, 100));
  std::string fault_case, lateral_case, trace_path;
  int only_seed = 0;
  bool lateral_objects = false;
  cli.add_flag("--lateral-objects", lateral_objects,
               "lateral runs: the simulator reports its object list to the guard (off by default, as in every "
               "command: see docs/supervisor.md)");
  cli.add_option("--lateral-case", lateral_case, "run only this lateral case (its name in the table, e.g. \"random walk\")");
  cli.add_option("--case", fault_case, "run only this fault case (its name in the table, e.g. \"frame drop\")");
  cli.add_option("--seed", only_seed, "run only this seed (of 1..--seeds, 1..--lateral-seeds)")->check(CLI::Range(1, 100));
  cli.add_option("--trace", trace_path, "per-tick CSV of every run");
  CLI11_PARSE(cli, argc, argv);
  if (lateral_tracks.empty()) {
    lateral_tracks.push_back(track_path);
    for (const char* f : {"assets/tracks/heldout/gen_9001.yaml", "assets/tracks/heldout/gen_9002.yaml"})
      if (std::ifstream(f)) lateral_tracks.emplace_back(f);
  }
  try {
    const sp::sim::Track track = sp::sim::Track::load(track_path);
    std::ostringstream md;
    sp::app::write_fault_matrix_header(md, seeds);
    int failed = 0;
    std::ofstream trace;
    if (!trace_path.empty()) {
      trace.open(trace_path);
      if (!trace) throw std::runtime_error("cannot write " + trace_path);
    }
    for (const char* p : {"oracle", "net"}) {
      if (seeds == 0 || (policy != "both" && policy != p)) continue;
      sp::app::FaultRunOptions options;
      options.run.policy = p;
      if (trace.is_open()) options.trace = &trace;
      std::cerr << "fault matrix: " << p << " perception, " << seeds << " seeds per case\n";
      const auto matrix = sp::app::run_fault_matrix(
          track, sp::app::FaultMatrixSelection{seeds, fault_case, static_cast<std::uint64_t>(only_seed)}, options);
      sp::app::write_fault_matrix_section(
          md, std::string("Perception: ") + (std::string(p) == "net" ? "shipped networks" : "privileged oracle"),
          matrix);
      for (const auto& s : matrix) failed += static_cast<int>(s.runs.size()) - s.passed();
    }
    for (const char* p : {"oracle", "net"}) {
      if (lateral_seeds == 0 || (policy != "both" && policy != p)) continue;
      sp::app::LateralFaultOptions options;
      options.run.policy = p;
      if (std::string(p) == "net") options.run.speed_net = true;
      if (trace.is_open()) options.trace = &trace;
      options.run.car.report_objects = lateral_objects;
      std::vector<sp::app::LateralFaultResult> results;
      std::string names;
      for (const std::string& f : lateral_tracks) {
        const sp::sim::Track t = sp::sim::Track::load(f);
        names += (names.empty() ? "" : ", ") + std::string("`") + f + "`";
        for (const auto& spec : sp::app::kLateralFaults)
          for (int seed = 1; seed <= lateral_seeds; ++seed) {
            if (!lateral_case.empty() && lateral_case != spec.name) continue;
            if (only_seed != 0 && only_seed != seed) continue;
            if (trace.is_open()) trace << "# " << f << ", " << spec.name << ", seed " << seed << "\n";
            std::cerr << "lateral fault matrix: " << p << ", " << f << ", " << spec.name << ", seed " << seed << "\n";
            results.push_back(sp::app::run_lateral_fault(t, spec.id, static_cast<std::uint64_t>(seed), options));
            failed += results.back().passed ? 0 : 1;
          }
      }
      sp::app::write_lateral_fault_section(
          md,
          std::string("Lateral faults, base policy: ") + (std::string(p) == "net" ? "shipped networks" : "oracle") +
              " (" + std::to_string(lateral_seeds) + " seeds on " + names + ")",
          results);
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
