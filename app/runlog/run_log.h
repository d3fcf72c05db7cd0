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

#include "app/stack/driving_stack.h"

namespace sp::runlog {

struct RunLogHeader {
  int version = 1;
  std::string controller_file = "assets/controllers/speed_controller.yaml";
  std::string track;
  std::uint64_t seed = 0;
  std::string policy;
};

/// What a tick line holds: the inputs, and the outputs as logged (compared by replay).
struct LoggedTick {
  app::TickInputs inputs;
  app::TickOutputs outputs;
  int line = 0;
};

class RunLogWriter {
 public:
  explicit RunLogWriter(const std::string& path, const RunLogHeader& header = {});
  void write(const app::TickRecord& record);
  void write(const app::TickInputs& in, const app::TickOutputs& out);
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
std::string tick_to_line(const app::TickInputs& in, const app::TickOutputs& out);
LoggedTick tick_from_line(const std::string& line, const std::string& source, int line_no);

}  // namespace sp::runlog
