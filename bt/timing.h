// Elapsed-time test shared by Timeout, Delay and Sleep. Times come from the injected sp::Clock;
// the tolerance absorbs the microsecond -> second rounding of SimClock::now_s(), so "advance
// 500 ms" satisfies a 500 ms wait exactly.
#pragma once

namespace sp::bt {

inline constexpr double kTimeTolerance_s = 1e-9;

inline bool hasElapsed(double start_s, double now_s, double duration_s) {
  return now_s - start_s >= duration_s - kTimeTolerance_s;
}

}  // namespace sp::bt
