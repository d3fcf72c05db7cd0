#include "app/recording/speed_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/types.h"

namespace sp::rec {
namespace {

using data::Limits;

double parse_number(std::string_view s, const std::string& path, int line, const char* what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    throw data::DatasetError(path, line, std::string(what) + ": '" + data::clip(s) + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<SpeedSample> read_speed_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw data::DatasetError(path, 0, "cannot open speed log");
  std::string line;
  int n = 1;
  auto next = [&] {
    const data::LineRead r = data::getline_bounded(in, line, Limits::kMaxCsvLineChars);
    if (r == data::LineRead::kTooLong)
      throw data::DatasetError(path, n, "line longer than " + std::to_string(Limits::kMaxCsvLineChars) +
                                            " characters (refused)");
    return r == data::LineRead::kOk;
  };
  if (!next()) throw data::DatasetError(path, 1, "empty speed log");
  if (line != "t_s,speed_mps")
    throw data::DatasetError(path, 1, "header must be 't_s,speed_mps', found '" + data::clip(line) + "'");
  std::vector<SpeedSample> out;
  for (++n; next(); ++n) {
    if (line.empty()) continue;
    if (out.size() >= Limits::kMaxSpeedLogRows)
      throw data::DatasetError(path, n, "more than " + std::to_string(Limits::kMaxSpeedLogRows) + " samples (refused)");
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos)
      throw data::DatasetError(path, n, "expected 2 columns 't_s,speed_mps'");
    const std::string_view view(line);
    SpeedSample s{parse_number(view.substr(0, comma), path, n, "t_s"),
                  parse_number(view.substr(comma + 1), path, n, "speed_mps")};
    if (s.speed_mps < 0.0) throw data::DatasetError(path, n, "speed_mps: negative speed");
    if (s.speed_mps > Limits::kMaxSpeedMps)
      throw data::DatasetError(path, n, "speed_mps: above " + std::to_string(static_cast<int>(Limits::kMaxSpeedMps)) +
                                            " m/s (refused)");
    if (std::abs(s.t_s) > Limits::kMaxTimeS) throw data::DatasetError(path, n, "t_s: beyond 1e9 s (refused)");
    if (!out.empty() && s.t_s <= out.back().t_s) throw data::DatasetError(path, n, "t_s not strictly increasing");
    out.push_back(s);
  }
  if (out.size() < 2) throw data::DatasetError(path, n, "needs at least 2 samples");
  return out;
}

double speed_at(const std::vector<SpeedSample>& log, double t_s) {
  if (t_s <= log.front().t_s) return log.front().speed_mps;
  if (t_s >= log.back().t_s) return log.back().speed_mps;
  const auto it = std::upper_bound(log.begin(), log.end(), t_s, [](double t, const SpeedSample& s) { return t < s.t_s; });
  const SpeedSample& b = *it;
  const SpeedSample& a = *(it - 1);
  return a.speed_mps + (b.speed_mps - a.speed_mps) * (t_s - a.t_s) / (b.t_s - a.t_s);
}

}  // namespace sp::rec
