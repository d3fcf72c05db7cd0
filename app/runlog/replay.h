// Replay: re-run the supervisor and the controllers (rt::ControlCore, the same code the tree
// calls) on a run log's inputs and compare with the logged outputs, tick by tick.
//
// Compared per tick: supervisor state, decided target speed and curvature, lateral source, effective cap,
// accel interval, forced acceleration, event kinds and details, the controllers' proposal, the
// gated command and the enabled axes. Doubles must agree exactly (the log is round-trip exact):
// any difference is a behaviour change. A tick numbered 0 after the first begins a new episode
// (endurance logs one per lap) and replays on a fresh core, as it ran.
//
// Contract: replay() never stops at the first difference; it returns up to max_reported of
// them in tick order plus the total count. The log's controller file must load (throws
// otherwise).
#pragma once

#include <string>
#include <vector>

#include "app/runlog/run_log.h"
#include "runtime/loop_config.h"

namespace sp::runlog {

struct ReplayDifference {
  std::uint64_t tick = 0;
  int line = 0;
  std::string field;
  std::string logged;
  std::string replayed;
};

struct ReplayReport {
  std::size_t ticks = 0;
  std::size_t differing_ticks = 0;
  std::vector<ReplayDifference> first;
};

ReplayReport replay(const RunLog& log, const rt::LoopConfig& config, std::size_t max_reported = 10);

}  // namespace sp::runlog
