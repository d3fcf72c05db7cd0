#include "app/recording/dataset_stats.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

#include "common/units.h"

namespace sp::rec {

DatasetStats compute_stats(const data::Dataset& ds) {
  DatasetStats s;
  s.sequences = ds.size();
  s.speed_histogram.assign(10, 0);
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const auto& info = ds.info(i);
    const auto& labels = ds.labels(i);
    s.frames += labels.size();
    ++s.sequences_by_kind[info.kind];
    s.frames_by_kind[info.kind] += labels.size();
    if (info.kind != "drive") continue;
    if (info.ends_with_stop) ++s.stops_by_cause[info.stop_cause.empty() ? "other" : info.stop_cause];
    if (info.is_restart) ++s.restarts;
    for (const auto& l : labels) {
      const auto bin = static_cast<std::size_t>(std::clamp(mps_to_kph(l.speed_mps) / 5.0, 0.0, 9.0));
      ++s.speed_histogram[bin];
    }
    s.duration_s += labels.size() / ds.meta().camera.rate_hz;
  }
  return s;
}

std::string format_stats(const data::Dataset& ds, const DatasetStats& s) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "dataset %s (%s, track %s, seed %llu)\n", ds.id().c_str(), ds.meta().source.c_str(),
                ds.meta().track.c_str(), static_cast<unsigned long long>(ds.meta().seed));
  out += buf;
  std::snprintf(buf, sizeof buf, "  %zu sequences, %zu frames, %.1f min of driving at %.0f Hz\n", s.sequences, s.frames,
                s.duration_s / 60.0, ds.meta().camera.rate_hz);
  out += buf;
  for (const auto& [k, n] : s.sequences_by_kind) {
    std::snprintf(buf, sizeof buf, "  kind %-12s %5zu sequences %7zu frames\n", k.c_str(), n, s.frames_by_kind.at(k));
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "  restarts: %zu\n", s.restarts);
  out += buf;
  for (const auto& [c, n] : s.stops_by_cause) {
    std::snprintf(buf, sizeof buf, "  stops behind %-13s %d\n", c.c_str(), n);
    out += buf;
  }
  if (!ds.partial_sequences().empty()) {
    std::snprintf(buf, sizeof buf, "  skipped %zu partial sequence(s), e.g. %s\n", ds.partial_sequences().size(),
                  ds.partial_sequences().front().c_str());
    out += buf;
  }
  out += "  speed histogram (drive frames):\n";
  const std::size_t peak = std::max<std::size_t>(1, *std::max_element(s.speed_histogram.begin(), s.speed_histogram.end()));
  for (std::size_t b = 0; b < s.speed_histogram.size(); ++b) {
    const int bar = static_cast<int>(50.0 * s.speed_histogram[b] / peak);
    std::snprintf(buf, sizeof buf, "   %2zu-%2zu%s kph %7zu %s\n", b * 5, b * 5 + 5, b == 9 ? "+" : " ", s.speed_histogram[b],
                  std::string(static_cast<std::size_t>(bar), '#').c_str());
    out += buf;
  }
  return out;
}

cv::Mat contact_sheet(const data::Dataset& ds, int count) {
  std::vector<std::pair<std::size_t, std::size_t>> picks;
  std::vector<std::pair<std::size_t, std::size_t>> all, lat;
  for (std::size_t i = 0; i < ds.size(); ++i)
    for (std::size_t k = 0; k < ds.labels(i).size(); k += 7)
      (ds.info(i).kind == "lateral_aug" ? lat : all).emplace_back(i, k);
  const int n_lat = lat.empty() ? 0 : std::max(1, count / 6);
  const int n_drive = count - n_lat;
  for (int j = 0; j < n_drive && !all.empty(); ++j) picks.push_back(all[all.size() * static_cast<std::size_t>(j) / static_cast<std::size_t>(n_drive)]);
  for (int j = 0; j < n_lat; ++j) picks.push_back(lat[lat.size() * static_cast<std::size_t>(j) / static_cast<std::size_t>(n_lat)]);
  const int cols = 4, w = ds.meta().camera.width, h = ds.meta().camera.height, cap = 30;
  const int rows = std::max(1, (static_cast<int>(picks.size()) + cols - 1) / cols);
  cv::Mat sheet(rows * (h + cap), cols * w, CV_8UC3, cv::Scalar(20, 20, 20));
  for (std::size_t j = 0; j < picks.size(); ++j) {
    const auto [seq, k] = picks[j];
    const data::FrameLabel& l = ds.labels(seq)[k];
    const int x = static_cast<int>(j % cols) * w, y = static_cast<int>(j / cols) * (h + cap);
    ds.frame(seq, k).copyTo(sheet(cv::Rect(x, y, w, h)));
    char a[128], b[128];
    std::snprintf(a, sizeof a, "%s f%zu lap %d %s", ds.info(seq).name.c_str(), k, l.lap, ds.info(seq).kind.c_str());
    std::snprintf(b, sizeof b, "v %.1f label %.1f kph k %.3f %s", mps_to_kph(l.speed_mps), mps_to_kph(l.label_speed_mps),
                  l.curvature_1pm, l.stop_cause.c_str());
    cv::putText(sheet, a, {x + 3, y + h + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.36, cv::Scalar(220, 220, 220), 1, cv::LINE_AA);
    cv::putText(sheet, b, {x + 3, y + h + 26}, cv::FONT_HERSHEY_SIMPLEX, 0.36, cv::Scalar(120, 220, 255), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace sp::rec
