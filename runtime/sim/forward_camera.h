// The simulator's forward camera (track_sim/camera_renderer.h) behind the SimCamera seam, with
// appearance randomization per lap: lap k renders with Appearance::draw(mix_seed(seed, k))
// (time of day, weather, exposure, noise), so endurance laps see varied weather.
//
// Contract: capture() is a pure function of (session state, sequence) given the seed; it never
// throws once constructed.
#pragma once

#include "runtime/sim/sim_camera.h"
#include "track_sim/camera_renderer.h"

namespace sp::rt {

class ForwardCamera final : public SimCamera {
 public:
  ForwardCamera(const sim::Track& track, std::uint64_t seed, bool randomize_appearance = true);
  cv::Mat capture(const sim::SimSession& session, std::uint64_t sequence) override;
  [[nodiscard]] const sim::Appearance& appearance() const { return renderer_.appearance(); }
  [[nodiscard]] std::string appearance_json() const override { return renderer_.appearance().to_json(); }

 private:
  sim::CameraRenderer renderer_;
  std::uint64_t seed_;
  bool randomize_;
  int lap_ = -1;
};

}  // namespace sp::rt
