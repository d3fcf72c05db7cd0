#include "nets/dataset/augment_zoom_stop.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace sp::data {

cv::Mat centre_zoom(const cv::Mat& img, double factor) {
  factor = std::max(1.0, factor);
  const double w = img.cols / factor, h = img.rows / factor;
  const cv::Rect2d roi((img.cols - w) / 2.0, (img.rows - h) / 2.0, w, h);
  // Affine map of the centred ROI onto the full frame (sub-pixel exact, no integer rounding).
  const cv::Mat m = (cv::Mat_<double>(2, 3) << factor, 0, -roi.x * factor, 0, factor, -roi.y * factor);
  cv::Mat out;
  cv::warpAffine(img, out, m, img.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

bool qualifies_for_zoom_stop(const SequenceInfo& info) {
  return info.kind == "drive" && info.ends_with_stop &&
         (info.stop_cause == "barrier" || info.stop_cause == "triangle" || info.stop_cause == "lead_vehicle");
}

std::optional<Sequence> make_zoom_stop(const Sequence& seq, const ZoomStopConfig& cfg, double frame_dt_s) {
  if (!cfg.enabled || !qualifies_for_zoom_stop(seq.info) || seq.labels.empty() ||
      seq.frames.size() != seq.labels.size())
    return std::nullopt;
  // The last frame at rest with the obstacle still binding: a stop sequence also holds the
  // moments after the barrier started opening or the triangle was removed, which must not be
  // zoomed; a barrier must still be fully closed.
  std::size_t last_i = seq.labels.size();
  for (std::size_t k = seq.labels.size(); k-- > 0;)
    if (seq.labels[k].stop_cause == seq.info.stop_cause && seq.labels[k].speed_mps < cfg.stopped_mps &&
        (seq.info.stop_cause != "barrier" || seq.labels[k].barrier_state == "closed")) {
      last_i = k;
      break;
    }
  if (last_i == seq.labels.size()) return std::nullopt;
  Sequence out;
  out.info = seq.info;
  out.info.kind = "zoom_stop";
  out.frames.assign(seq.frames.begin(), seq.frames.begin() + static_cast<std::ptrdiff_t>(last_i + 1));
  out.labels.assign(seq.labels.begin(), seq.labels.begin() + static_cast<std::ptrdiff_t>(last_i + 1));
  const cv::Mat& last = seq.frames[last_i];
  const FrameLabel base = seq.labels[last_i];
  for (int k = 1; k <= cfg.frames; ++k) {
    const double zoom = 1.0 + (cfg.max_zoom - 1.0) * k / cfg.frames;
    out.frames.push_back(centre_zoom(last, zoom));
    FrameLabel l = base;
    l.frame = static_cast<int>(out.labels.size());
    l.t_s = base.t_s + k * frame_dt_s;
    l.speed_mps = 0.0;
    l.accel_mps2 = 0.0;
    l.label_speed_mps = 0.0;
    l.target_speed_mps = 0.0;
    l.stop_dist_m = 0.0;
    out.labels.push_back(l);
  }
  out.info.frames = static_cast<int>(out.labels.size());
  return out;
}

}  // namespace sp::data
