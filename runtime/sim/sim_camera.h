// The simulated camera seam: what produces the frame the policies see at the camera rate.
//
// SimCamera is the interface (the forward camera renderer of track_sim plugs in behind it);
// ChaseMapCamera is a small synthetic source: the top-down map cropped around the car, turned
// so the car's heading points up, with the dynamic objects (barrier arms, triangles, lead car)
// drawn and seeded sensor noise, so consecutive frames are never bit-identical (the frozen-frame
// watchdog must stay quiet on a healthy camera, as it does on a real sensor).
//
// Contract: capture() returns a BGR 8-bit frame of the configured size; the same session state
// and sequence number give the same pixels (noise is seeded by mix_seed(seed, sequence)).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "track_sim/map_renderer.h"
#include "track_sim/sim_session.h"

namespace sp::rt {

class SimCamera {
 public:
  virtual ~SimCamera() = default;
  virtual cv::Mat capture(const sim::SimSession& session, std::uint64_t sequence) = 0;
  /// The look of the last capture as JSON (sim::Appearance::to_json()); "{}" when it has none.
  [[nodiscard]] virtual std::string appearance_json() const { return "{}"; }
};

struct ChaseMapCameraConfig {
  int width_px = 320;
  int height_px = 240;
  double px_per_m = 8.0;        ///< map scale of the crop
  double ahead_fraction = 0.8;  ///< the car sits this far down the image
  double noise_sigma = 3.0;     ///< sensor noise amplitude (8-bit levels, +- 2 sigma uniform)
  std::uint64_t seed = 1;
};

class ChaseMapCamera final : public SimCamera {
 public:
  ChaseMapCamera(const sim::Track& track, ChaseMapCameraConfig config);
  cv::Mat capture(const sim::SimSession& session, std::uint64_t sequence) override;

 private:
  static constexpr int kNoiseFields = 4;
  ChaseMapCameraConfig config_;
  sim::MapRenderer map_;
  std::vector<cv::Mat> noise_up_, noise_down_;
};

/// World metres -> pixels of an image derived from `map`'s picture by an optional 2x3 affine.
struct MapToPixel {
  const sim::MapRenderer* map = nullptr;
  double px_per_m = 1.0;  ///< scale of the resulting image
  cv::Mat affine;         ///< CV_64F 2x3 applied after map->to_px; empty: identity
  [[nodiscard]] cv::Point pt(const Eigen::Vector2d& p) const;
};

/// Draws the session's dynamic objects (barrier arms, triangles, lead car, ego) (shared by the
/// chase camera and the HUD minimap).
void draw_dynamic_objects(cv::Mat& img, const MapToPixel& map, const sim::SimSession& session);


}  // namespace sp::rt
