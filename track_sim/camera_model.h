// The forward camera's pinhole model: intrinsics from the image size and horizontal FOV,
// extrinsics from the vehicle pose (camera at the windshield, `height_m` up, pitched down by
// `pitch_rad`). Camera frame: x right, y down, z forward; world frame: x, y on the ground, z up.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "common/vehicle_state.h"

namespace sp::sim {

struct CameraConfig {
  int width_px = 320;
  int height_px = 240;
  double hfov_deg = 60.0;
  double height_m = 1.3;        ///< lens above the ground
  double forward_m = 0.5;       ///< lens ahead of the vehicle's centre (windshield)
  double pitch_deg = 2.0;       ///< nominal downward pitch
  double near_m = 0.3;          ///< near clipping plane
  double far_m = 80.0;          ///< objects beyond this are culled

  [[nodiscard]] std::string validate() const;
};

class CameraModel {
 public:
  /// `pose` is the vehicle's pose; `pitch_rad` the actual downward pitch (nominal + jitter).
  CameraModel(const CameraConfig& cfg, const Pose2& pose, double pitch_rad);

  [[nodiscard]] double focal_px() const { return f_; }
  [[nodiscard]] double cx() const { return cx_; }
  [[nodiscard]] double cy() const { return cy_; }
  [[nodiscard]] const Eigen::Vector3d& position() const { return c_; }
  [[nodiscard]] double yaw_rad() const { return yaw_; }
  [[nodiscard]] double pitch_rad() const { return pitch_; }
  /// Image row of the horizon (may lie outside the image).
  [[nodiscard]] double horizon_row() const;

  /// World point -> camera frame.
  [[nodiscard]] Eigen::Vector3d to_camera(const Eigen::Vector3d& p_world) const { return r_ * (p_world - c_); }
  /// Camera-frame point (z > 0) -> pixel.
  [[nodiscard]] Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const {
    return {cx_ + f_ * p_cam.x() / p_cam.z(), cy_ + f_ * p_cam.y() / p_cam.z()};
  }
  /// Horizontal ground distance seen at image row `row` (nullopt at or above the horizon).
  [[nodiscard]] std::optional<double> ground_distance_at_row(double row) const;

  /// 3x3 homography (row-major) from ground-plane coordinates (X, Y, 1) to pixels.
  [[nodiscard]] Eigen::Matrix3d ground_to_image() const;

 private:
  double f_, cx_, cy_;
  double yaw_, pitch_;
  Eigen::Vector3d c_;
  Eigen::Matrix3d r_;  ///< rows: camera x, y, z axes in world coordinates
};

}  // namespace sp::sim
