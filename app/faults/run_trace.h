// The per-tick trace of a fault run (a CSV row per control tick: the pose in the lane, the
// supervisor's state, lateral source and guard prediction, the binding cap and the faults), shared
// by the fault matrix and the lateral-fault matrix: `speedpilot_fault_matrix --trace FILE`, to see
// why one run failed.
#pragma once

#include <iosfwd>

#include "runtime/sim/sim_run.h"

namespace sp::app {

void write_run_trace_header(std::ostream& out);
/// One row for the tick `run` has just made; `injected`: the fault is active.
void write_run_trace_row(std::ostream& out, const rt::SimRun& run, bool injected);

}  // namespace sp::app
