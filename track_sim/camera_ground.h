// The ground seen by the camera: a top-down texture of the whole track (asphalt with grain,
// white edge lines, the driven lane's dashed line, grass with texture, parking bays, the start
// strip) pre-rendered once at 20 px/m with a material channel, and warped into the image
// through the camera's ground homography. Three mip levels (20, 5, 1.25 px/m) are used by
// distance band so that far ground does not alias.
//
// Contract: the texture depends on the track only; appearance (light, wetness, haze) is applied
// when shading, so one GroundTexture serves every seed.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "track_sim/appearance.h"
#include "track_sim/camera_model.h"
#include "track_sim/track.h"

namespace sp::sim {

/// Material channel values: paved-ness is material / 100 clamped to 1 (AA edges blend).
inline constexpr int kMatGrass = 0;
inline constexpr int kMatAsphalt = 100;
inline constexpr int kMatParking = 150;
inline constexpr int kMatMarking = 200;

class GroundTexture {
 public:
  explicit GroundTexture(const Track& track, double px_per_m = 20.0, double margin_m = 30.0);

  /// Warps the ground into rows [row0, out.rows) of `out` (CV_8UC4, B G R material).
  void warp(const CameraModel& cam, int row0, cv::Mat& out) const;

  /// The level-0 texture (BGR + material), for pictures.
  [[nodiscard]] const cv::Mat& texture() const { return levels_.front(); }
  [[nodiscard]] double px_per_m() const { return ppm_; }

 private:
  void draw(const Track& track);
  [[nodiscard]] cv::Point to_px(const Eigen::Vector2d& p) const;

  double ppm_;
  Eigen::Vector2d origin_;  ///< world (x_min, y_max): texel (0, 0)
  std::vector<cv::Mat> levels_;
};

}  // namespace sp::sim
