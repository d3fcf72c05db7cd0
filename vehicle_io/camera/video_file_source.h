// Frames from a video file through OpenCV's VideoCapture (FFmpeg back-end in Debian's OpenCV).
//
// Stamps are deterministic: stamp_s = frame_index / fps, where frame_index is the decoder's
// position (CAP_PROP_POS_FRAMES) so that frames the decoder skips show up as drops, and fps is
// the file's (CAP_PROP_FPS) unless overridden. The constructor throws std::runtime_error
// naming the file when it cannot be opened or has no usable fps. Frames are optionally resized
// to (width, height); grey frames are converted to BGR.
#pragma once

#include <string>

#include <opencv2/videoio.hpp>

#include "vehicle_io/camera/frame_drop_detector.h"
#include "vehicle_io/camera/frame_source.h"

namespace sp::io {

struct VideoFileConfig {
  std::string path;
  double fps_override = 0.0;  ///< > 0 replaces the file's fps
  int width = 0;              ///< 0 keeps the file's size (both or neither)
  int height = 0;
  void validate() const;  ///< throws std::invalid_argument
};

class VideoFileSource final : public FrameSource {
 public:
  explicit VideoFileSource(VideoFileConfig config);
  [[nodiscard]] std::optional<Frame> next() override;
  [[nodiscard]] FrameSourceStats stats() const override;
  [[nodiscard]] double fps() const { return fps_; }

 private:
  VideoFileConfig config_;
  cv::VideoCapture capture_;
  double fps_ = 0.0;
  FrameDropDetector drops_{FrameDropConfig{}};
  std::uint64_t seq_ = 0;
  std::uint64_t next_index_ = 0;
  std::uint64_t read_failures_ = 0;
};

/// Shared by the sources: grey -> BGR, BGRA -> BGR, optional resize. Empty in -> empty out.
[[nodiscard]] cv::Mat to_bgr(const cv::Mat& in, int width, int height);

}  // namespace sp::io
