// The speed log of `speedpilot import`: CSV with the header `t_s,speed_mps`, then one sample per
// line, strictly increasing t_s, any rate. Torch-free; fuzzed (tests/fuzz/nets/fuzz_speed_log).
//
// Contract: read_speed_log() throws data::DatasetError(file, line, reason) for a missing file, a
// wrong header, a line that is not two finite numbers, a line longer than kMaxCsvLineChars
// (never read whole), more than kMaxSpeedLogRows samples, a speed < 0 or > kMaxSpeedMps, |t_s|
// > kMaxTimeS, t_s not strictly increasing, or fewer than 2 samples (bounds: data::Limits).
// Offending tokens are clipped in the message. speed_at() interpolates linearly, clamped to
// the ends.
#pragma once

#include <string>
#include <vector>

namespace sp::rec {

struct SpeedSample {
  double t_s = 0.0;
  double speed_mps = 0.0;
};

std::vector<SpeedSample> read_speed_log(const std::string& path);
double speed_at(const std::vector<SpeedSample>& log, double t_s);

}  // namespace sp::rec
