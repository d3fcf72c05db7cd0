// "Nice" axis ranges and tick positions (1-2-5 steps), pure and independent of drawing.
//
// Contract: nice_ticks(lo, hi, n) returns ticks at multiples of a step in {1,2,5}·10^k, covering
// [lo, hi] with about n intervals; the returned range is [first tick, last tick] ⊇ [lo, hi].
// A degenerate or non-finite range is widened to something drawable (never throws).
#pragma once

#include <string>
#include <vector>

namespace sp::plot {

struct AxisTicks {
  double lo = 0.0;  ///< axis range, a multiple of step
  double hi = 1.0;
  double step = 0.2;
  std::vector<double> values;
};

AxisTicks nice_ticks(double lo, double hi, int target_intervals = 5);

/// Tick label with just enough decimals for `step` ("0.25", "10", "-3.5").
std::string format_tick(double value, double step);

}  // namespace sp::plot
