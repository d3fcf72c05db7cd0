// The closed-loop fault matrix: every case of kFaultCases over several seeds, summarised per
// case, and written as the markdown table of docs/fault_matrix.md.
//
// Contract: deterministic (same track, seeds and options -> same table). The report is
// generated from the runs, never edited by hand: `speedpilot_fault_matrix --out FILE`.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "app/faults/fault_run.h"

namespace sp::app {

struct FaultCaseSummary {
  FaultCaseId id = FaultCaseId::kCameraFreeze;
  std::vector<FaultRunResult> runs;

  [[nodiscard]] int passed() const;
  [[nodiscard]] std::optional<double> max_reaction_s() const;
  [[nodiscard]] std::optional<double> max_safe_s() const;
  /// The safe-state bound of the run that reached its safe state last (the table's pair).
  [[nodiscard]] double bound_of_slowest_safe_s() const;
  [[nodiscard]] double max_decel_mps2() const;  ///< most negative
  [[nodiscard]] double max_jerk_mps3() const;
  [[nodiscard]] int collisions() const;
};

/// Which runs of the matrix to make: every case (or the one named), seeds 1..n_seeds (or one).
struct FaultMatrixSelection {
  int n_seeds = 5;
  std::string only_case;       ///< a case's name in the table ("" = every case)
  std::uint64_t only_seed = 0; ///< 0 = every seed
};

/// Seeds 1..n_seeds for every case.
[[nodiscard]] std::vector<FaultCaseSummary> run_fault_matrix(const sim::Track& track, int n_seeds,
                                                             const FaultRunOptions& options = {});
[[nodiscard]] std::vector<FaultCaseSummary> run_fault_matrix(const sim::Track& track,
                                                             const FaultMatrixSelection& selection,
                                                             const FaultRunOptions& options = {});

/// The markdown page: how the matrix runs, then one section (a row per case) per policy.
void write_fault_matrix_header(std::ostream& out, int n_seeds);
void write_fault_matrix_section(std::ostream& out, const std::string& title,
                                const std::vector<FaultCaseSummary>& matrix);
/// Header + one "privileged oracle" section.
void write_fault_matrix_markdown(std::ostream& out, const std::vector<FaultCaseSummary>& matrix,
                                 int n_seeds);

}  // namespace sp::app
