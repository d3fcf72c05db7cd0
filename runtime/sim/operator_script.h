// Scripted operator for headless demos and tests: timed key events, one per line.
//
//   # comment                    (blank lines and '#' comments are ignored)
//   1.0  e                       tap: engage button for one tick
//   12.5 g down                  hold gas ...
//   14.0 g up                    ... release it
//   20.0 b                       tap brake (one tick): disengages at once
//   30.0 q                       quit
//
// Fields: t_s (seconds of simulated time, >= 0, non-decreasing), key (one of e b g a d c o t q),
// optional edge `down` | `up` (default: tap). Contract: parse errors throw std::runtime_error
// "FILE:LINE: reason". due(t_s) returns, in file order, every event with t <= t_s not yet
// returned.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "runtime/sim/operator.h"

namespace sp::rt {

struct ScriptEvent {
  double t_s = 0.0;
  char key = 'e';
  KeyEdge edge = KeyEdge::kTap;
  int line = 0;
};

class OperatorScript {
 public:
  static OperatorScript parse(const std::string& text, const std::string& source_name);
  static OperatorScript load(const std::string& path);
  /// The default demo script: engage at t = 1 s.
  static OperatorScript default_demo();

  std::vector<ScriptEvent> due(double t_s);
  [[nodiscard]] const std::vector<ScriptEvent>& events() const { return events_; }

 private:
  std::vector<ScriptEvent> events_;
  std::size_t next_ = 0;
};

}  // namespace sp::rt
