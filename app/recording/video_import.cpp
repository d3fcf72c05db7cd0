#include "app/recording/video_import.h"
#include "common/fnv1a.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "nets/dataset/stop_segmenter.h"
#include "nets/dataset/dataset_writer.h"

namespace sp::rec {
ImportSummary import_video(const std::string& video, const std::string& speed_log, const std::string& out_dir,
                           const ImportOptions& o) {
  const std::vector<SpeedSample> log = read_speed_log(speed_log);
  if (!std::filesystem::exists(video)) throw data::DatasetError(video, 0, "video file not found");
  cv::VideoCapture cap(video);
  if (!cap.isOpened()) throw data::DatasetError(video, 0, "cannot open video (unsupported container or codec)");
  const double fps = o.fps > 0.0 ? o.fps : cap.get(cv::CAP_PROP_FPS);
  if (!(fps > 0.0 && fps < 1000.0)) throw data::DatasetError(video, 0, "frame rate unknown; pass --fps");
  data::DatasetMeta meta;
  const std::uint64_t h = fnv1a(std::filesystem::path(video).filename().string() + speed_log);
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
