// Run log: every control tick's inputs, outputs, supervisor state and events, as JSON lines
// (format in docs/demo.md). Line 1 is a header {"runlog":1, "controller_file":..., ...}; each
// further line is one tick. Doubles are written with round-trip precision, non-finite values as
// the strings "nan", "inf", "-inf", so a replay sees bit-identical inputs.
//
// Contract: RunLogWriter throws std::runtime_error when the file cannot be opened; read_run_log
// throws std::runtime_error "FILE:LINE: reason" for a malformed line.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "runtime/control_loop.h"

namespace sp::runlog {

/// Version 3: the one runtime's tick (map-follow curvature in, enabled axes out) with the
/// swept-path guard's inputs (corridor, perceived obstacles) and the lateral source, so that a
/// tick the guard or the lane-tracking check acted on replays too. The corridor makes a tick
/// line ~3 kB (64 points at round-trip precision).
inline constexpr int kRunLogVersion = 3;

struct RunLogHeader {
  int version = kRunLogVersion;
  std::string controller_file = "assets/controllers/speed_controller.yaml";
  std::string track;
  std::uint64_t seed = 0;
  std::string policy;
};

/// What a tick line holds: the inputs, and the outputs as logged (compared by replay).
struct LoggedTick {
  rt::TickInputs inputs;
  rt::TickOutputs outputs;
  int line = 0;
};

class RunLogWriter {
 public:
  explicit RunLogWriter(const std::string& path, const RunLogHeader& header = {});
  void write(const rt::TickRecord& record);
  void write(const rt::TickInputs& in, const rt::TickOutputs& out);
  [[nodiscard]] std::size_t ticks() const { return ticks_; }

 private:
  std::ofstream out_;
  std::string path_;
  std::size_t ticks_ = 0;
};

struct RunLog {
  RunLogHeader header;
  std::vector<LoggedTick> ticks;
};

RunLog read_run_log(const std::string& path);
/// One tick as its JSON line (what the writer writes), and back.
std::string tick_to_line(const rt::TickInputs& in, const rt::TickOutputs& out);
LoggedTick tick_from_line(const std::string& line, const std::string& source, int line_no);

}  // namespace sp::runlog
