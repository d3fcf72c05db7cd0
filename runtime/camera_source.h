// Where the loop's frames come from when the vehicle is not the simulator in-process: a
// camera polled at the control rate. poll(t_s) returns a frame when a new one is available at
// t_s (stamped on the port's clock), nullopt otherwise. exhausted() is true when the source
// has ended (end of a video file, a device that stopped).
//
// Implementations: FrameSourceCamera (a V4L2 device or a video file, vehicle_io/camera,
// paced at its own frame period on the port's clock) and, for the simulated car behind a CAN
// link, the car's renderer (runtime/sim/can_sim_vehicle.h).
#pragma once

#include <memory>
#include <optional>

#include "runtime/vehicle_port.h"
#include "vehicle_io/camera/frame_source.h"

namespace sp::rt {

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  virtual std::optional<CameraFrame> poll(double t_s) = 0;
  [[nodiscard]] virtual bool exhausted() const { return false; }
};

/// A vehicle_io FrameSource delivered at a fixed period on the port's clock: the first frame
/// at the first poll, then one every period_s (the source's own stamps are kept only for its
/// drop statistics). A device delivers in real time; a video file is paced by this period.
class FrameSourceCamera final : public CameraSource {
 public:
  FrameSourceCamera(std::unique_ptr<io::FrameSource> source, double period_s)
      : source_(std::move(source)), period_s_(period_s) {}
  std::optional<CameraFrame> poll(double t_s) override {
    if (done_ || t_s + 1e-9 < next_s_) return std::nullopt;
    next_s_ = (next_s_ < 0.0 ? t_s : next_s_) + period_s_;
    auto f = source_->next();
    if (!f) {
      done_ = true;
      return std::nullopt;
    }
    return CameraFrame{std::move(f->bgr), ++sequence_, t_s};
  }
  [[nodiscard]] bool exhausted() const override { return done_; }
  [[nodiscard]] const io::FrameSource& source() const { return *source_; }

 private:
  std::unique_ptr<io::FrameSource> source_;
  double period_s_;
  double next_s_ = -1.0;
  std::uint64_t sequence_ = 0;
  bool done_ = false;
};

}  // namespace sp::rt
