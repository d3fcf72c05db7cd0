#include "vehicle_io/camera/video_file_source.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace sp::io {

void VideoFileConfig::validate() const {
  if (path.empty()) throw std::invalid_argument("VideoFileConfig.path is empty");
  if (!std::isfinite(fps_override) || fps_override < 0.0)
    throw std::invalid_argument("VideoFileConfig.fps_override must be >= 0");
  if (width < 0 || height < 0 || (width == 0) != (height == 0)) {
    throw std::invalid_argument("VideoFileConfig.width/height: give both > 0 or neither");
  }
}

cv::Mat to_bgr(const cv::Mat& in, int width, int height) {
  if (in.empty()) return {};
  cv::Mat bgr;
  if (in.channels() == 1)
    cv::cvtColor(in, bgr, cv::COLOR_GRAY2BGR);
  else if (in.channels() == 4)
    cv::cvtColor(in, bgr, cv::COLOR_BGRA2BGR);
  else
    bgr = in;
  if (width > 0 && (bgr.cols != width || bgr.rows != height)) {
    cv::Mat resized;
    cv::resize(bgr, resized, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    return resized;
  }
  return bgr;
}

VideoFileSource::VideoFileSource(VideoFileConfig config) : config_(std::move(config)) {
  config_.validate();
  // FFmpeg only: CAP_ANY also probes the camera backends (gphoto2 / aravis enumerate USB
  // devices, and leak doing so) and the image-sequence reader, so the same file could open
  // differently from one machine to the next.
  if (!capture_.open(config_.path, cv::CAP_FFMPEG) || !capture_.isOpened()) {
    throw std::runtime_error("video file " + config_.path +
                             ": cannot open (missing, or no decoder for it)");
  }
  fps_ = config_.fps_override > 0.0 ? config_.fps_override : capture_.get(cv::CAP_PROP_FPS);
  if (!std::isfinite(fps_) || fps_ <= 0.0) {
    throw std::runtime_error("video file " + config_.path +
                             ": no frame rate in the file; set fps_override");
  }
  drops_ = FrameDropDetector(FrameDropConfig{1.0 / fps_, 1.5});
}

std::optional<Frame> VideoFileSource::next() {
  cv::Mat raw;
  if (!capture_.read(raw) || raw.empty()) return std::nullopt;
  // POS_FRAMES is the index of the next frame to decode, so this one is POS_FRAMES - 1.
  const double pos = capture_.get(cv::CAP_PROP_POS_FRAMES);
  const std::uint64_t index =
      (std::isfinite(pos) && pos >= 1.0 && static_cast<std::uint64_t>(pos) > next_index_)
          ? static_cast<std::uint64_t>(pos) - 1
          : next_index_;
  next_index_ = index + 1;
  Frame f;
  f.bgr = to_bgr(raw, config_.width, config_.height);
  if (f.bgr.empty() || f.bgr.type() != CV_8UC3) {
    ++read_failures_;
    return std::nullopt;
  }
  f.stamp_s = static_cast<double>(index) / fps_;
  f.seq = seq_++;
  drops_.observe(f.stamp_s);
  return f;
}

FrameSourceStats VideoFileSource::stats() const {
  FrameSourceStats s;
  s.delivered = seq_;
  s.drop_events = drops_.drop_events();
  s.frames_missed = drops_.frames_missed();
  s.non_monotonic = drops_.non_monotonic();
  s.read_failures = read_failures_;
  s.nominal_period_s = 1.0 / fps_;
  return s;
}

}  // namespace sp::io
