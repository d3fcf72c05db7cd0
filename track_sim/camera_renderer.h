// The forward camera: 320x240, 60 deg horizontal FOV, 1.3 m up at the windshield (camera_model.h).
// Each frame: sky gradient and a distant tree/building band, the ground through a homography
// (camera_ground.h), object shadows, depth-sorted shaded faces (painter's algorithm, far to
// near, clipped at the near plane, culled beyond far_m), then the appearance's weather (haze by
// distance, rain streaks, wet-road sky reflections), exposure and sensor noise.
//
// Contract: render() is a pure function of (track, appearance, pose, scene, frame index): the
// per-frame pitch jitter, rain and noise are drawn from mix_seed(appearance.seed, frame), so
// the same inputs give the same pixels. Nothing here reads a clock.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "track_sim/appearance.h"
#include "track_sim/camera_ground.h"
#include "track_sim/camera_model.h"
#include "track_sim/camera_scene.h"

namespace sp::sim {

class CameraRenderer {
 public:
  explicit CameraRenderer(const Track& track, CameraConfig config = {});

  void set_appearance(const Appearance& a);
  [[nodiscard]] const Appearance& appearance() const { return appearance_; }
  [[nodiscard]] const CameraConfig& config() const { return config_; }

  /// `pose` is the vehicle's pose (the camera sits at config.forward_m ahead of it).
  [[nodiscard]] cv::Mat render(const Pose2& pose, const SceneState& scene, std::uint64_t frame) const;
  /// Convenience: the world's current ego pose and scene.
  [[nodiscard]] cv::Mat render(const World& world, std::uint64_t frame) const;

 private:
  void draw_sky(cv::Mat& img, const CameraModel& cam) const;
  void shade_ground(const cv::Mat& ground4, cv::Mat& img, const CameraModel& cam, int row0) const;
  void draw_shadows(cv::Mat& img, const CameraModel& cam, const std::vector<const Mesh*>& meshes) const;
  void draw_faces(cv::Mat& img, const CameraModel& cam, const std::vector<const Mesh*>& meshes) const;
  void apply_sensor(cv::Mat& img, std::uint64_t frame) const;

  const Track& track_;
  CameraConfig config_;
  GroundTexture ground_;
  std::vector<Mesh> static_meshes_;
  std::vector<double> skyline_deg_;  ///< background band height per 0.25 deg of azimuth
  std::vector<std::uint8_t> skyline_kind_;  ///< 0 trees, 1 building
  Appearance appearance_;
  /// Sensor noise drawn once per appearance (drawing 230k normals per frame was half of the
  /// render time); each frame adds a bank image at a seeded offset, so frames stay
  /// deterministic and the noise pattern does not repeat in place.
  std::vector<cv::Mat> noise_bank_;
  std::array<double, 3> haze_bgr_{200, 200, 200};
  std::array<double, 3> zenith_bgr_{200, 150, 90};
  Eigen::Vector3d sun_dir_ = Eigen::Vector3d::UnitZ();
};

}  // namespace sp::sim
