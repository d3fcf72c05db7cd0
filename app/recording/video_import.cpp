#include "app/recording/video_import.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "nets/dataset/stop_segmenter.h"
#include "nets/dataset/dataset_writer.h"

namespace sp::rec {
namespace {

double parse_number(const std::string& s, const std::string& path, int line, const char* what) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    throw data::DatasetError(path, line, std::string(what) + ": '" + s + "' is not a finite number");
  return v;
}

}  // namespace

std::vector<SpeedSample> read_speed_log(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw data::DatasetError(path, 0, "cannot open speed log");
  std::string line;
  if (!std::getline(in, line)) throw data::DatasetError(path, 1, "empty speed log");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t_s,speed_mps") throw data::DatasetError(path, 1, "header must be 't_s,speed_mps'");
  std::vector<SpeedSample> out;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos)
      throw data::DatasetError(path, n, "expected 2 columns");
    SpeedSample s{parse_number(line.substr(0, comma), path, n, "t_s"),
                  parse_number(line.substr(comma + 1), path, n, "speed_mps")};
    if (s.speed_mps < 0.0) throw data::DatasetError(path, n, "negative speed");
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

ImportSummary import_video(const std::string& video, const std::string& speed_log, const std::string& out_dir,
                           const ImportOptions& o) {
  const std::vector<SpeedSample> log = read_speed_log(speed_log);
  if (!std::filesystem::exists(video)) throw data::DatasetError(video, 0, "video file not found");
  cv::VideoCapture cap(video);
  if (!cap.isOpened()) throw data::DatasetError(video, 0, "cannot open video (unsupported container or codec)");
  const double fps = o.fps > 0.0 ? o.fps : cap.get(cv::CAP_PROP_FPS);
  if (!(fps > 0.0 && fps < 1000.0)) throw data::DatasetError(video, 0, "frame rate unknown; pass --fps");
  data::DatasetMeta meta;
  std::uint64_t h = 1469598103934665603ull;
  for (char c : std::filesystem::path(video).filename().string() + speed_log)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(h & 0xffffffffu));
  meta.id = "import-" + std::filesystem::path(video).stem().string() + "-" + hex;
  meta.source = "import";
  meta.track = "real";
  meta.camera.rate_hz = fps;
  data::DatasetWriter writer(out_dir, meta);
  ImportSummary sum;
  sum.id = meta.id;
  data::StopSegmenter seg;
  bool restart = false;
  cv::Mat raw, img;
  for (int k = 0; cap.read(raw); ++k) {
    const double t = o.time_offset_s + k / fps;
    if (t < log.front().t_s || t > log.back().t_s) {
      ++sum.dropped;
      continue;
    }
    if (raw.cols != 320 || raw.rows != 240) cv::resize(raw, img, {320, 240}, 0, 0, cv::INTER_AREA);
    else img = raw;
    data::FrameLabel l;
    l.t_s = t;
    l.speed_mps = speed_at(log, t);
    const double eps = 0.5 / fps;
    l.accel_mps2 = (speed_at(log, t + eps) - speed_at(log, t - eps)) / (2 * eps);
    l.label_speed_mps = speed_at(log, t + o.label_horizon_s);
    l.target_speed_mps = l.label_speed_mps;
    const auto ev = seg.update(l.speed_mps);
    if (ev == data::StopSegmenter::Event::Departed && writer.sequence_open()) {
      writer.end_sequence(true, "");
      restart = true;
    }
    if (!writer.sequence_open()) {
      data::SequenceInfo info;
      info.is_restart = restart;
      info.style = "human";
      writer.begin_sequence(info);
    }
    writer.add_frame(img, l);
  }
  if (writer.sequence_open()) writer.end_sequence(seg.at_rest(), "");
  sum.frames = writer.frames_written();
  sum.sequences = writer.sequences().size();
  if (sum.frames == 0) throw data::DatasetError(video, 0, "no frame falls inside the speed log's time range");
  return sum;
}

}  // namespace sp::rec
