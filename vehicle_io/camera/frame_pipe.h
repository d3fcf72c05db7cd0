// Raw frames over a byte stream (a named pipe / FIFO between two processes on one machine):
// the camera cable between `speedpilot car-sim` (the simulated car renders its forward camera)
// and `speedpilot drive --camera pipe:PATH`, so the two processes can drive a lap together.
//
// Format, per frame: the magic "SPF1", then little-endian u64 sequence, f64 stamp_s (the
// writer's clock), u32 width, u32 height, then width*height*3 bytes BGR. Frames larger than
// 4096x4096 are refused.
//
// Contract: FramePipeWriter::write returns false when the reader went away (EPIPE), never
// throws after construction; FramePipeSource::next() returns nullopt at the end of the stream
// or on a malformed header (counted in stats().read_failures), never throws. Constructors
// throw std::runtime_error naming the path when it cannot be opened.
#pragma once

#include <cstdint>
#include <string>

#include "vehicle_io/camera/frame_source.h"

namespace sp::io {

inline constexpr std::uint32_t kFramePipeMaxSide = 4096;

class FramePipeWriter {
 public:
  explicit FramePipeWriter(const std::string& path);  ///< opens for writing (blocks for a reader)
  ~FramePipeWriter();
  FramePipeWriter(const FramePipeWriter&) = delete;
  FramePipeWriter& operator=(const FramePipeWriter&) = delete;
  bool write(const cv::Mat& bgr, std::uint64_t sequence, double stamp_s);

 private:
  int fd_ = -1;
};

class FramePipeSource final : public FrameSource {
 public:
  explicit FramePipeSource(const std::string& path);
  ~FramePipeSource() override;
  FramePipeSource(const FramePipeSource&) = delete;
  FramePipeSource& operator=(const FramePipeSource&) = delete;
  [[nodiscard]] std::optional<Frame> next() override;
  [[nodiscard]] FrameSourceStats stats() const override { return stats_; }

 private:
  int fd_ = -1;
  FrameSourceStats stats_;
};

}  // namespace sp::io
