#include "track_sim/camera_model.h"

#include <cmath>
#include <string>

#include "common/units.h"

namespace sp::sim {

std::string CameraConfig::validate() const {
  if (width_px < 16 || height_px < 16) return "camera width_px and height_px must be >= 16";
  if (!(hfov_deg > 10.0 && hfov_deg < 170.0)) return "camera hfov_deg must be in (10, 170)";
  if (!(height_m > 0.2 && height_m < 5.0)) return "camera height_m must be in (0.2, 5)";
  if (!(std::abs(pitch_deg) < 30.0)) return "camera pitch_deg must be in (-30, 30)";
  if (!(near_m > 0.0 && far_m > near_m)) return "camera needs 0 < near_m < far_m";
  return {};
}

CameraModel::CameraModel(const CameraConfig& cfg, const Pose2& pose, double pitch_rad)
    : f_((cfg.width_px / 2.0) / std::tan(deg_to_rad(cfg.hfov_deg) / 2.0)),
      cx_(cfg.width_px / 2.0),
      cy_(cfg.height_px / 2.0),
      yaw_(pose.yaw_rad),
      pitch_(pitch_rad) {
  const double cy = std::cos(yaw_), sy = std::sin(yaw_);
  const double cp = std::cos(pitch_), sp = std::sin(pitch_);
  c_ = {pose.x_m + cfg.forward_m * cy, pose.y_m + cfg.forward_m * sy, cfg.height_m};
  const Eigen::Vector3d z(cp * cy, cp * sy, -sp);  // forward, pitched down
  const Eigen::Vector3d x(sy, -cy, 0.0);           // right
  const Eigen::Vector3d y = z.cross(x);            // down
  r_.row(0) = x.transpose();
  r_.row(1) = y.transpose();
  r_.row(2) = z.transpose();
}

double CameraModel::horizon_row() const { return cy_ - f_ * std::tan(pitch_); }

std::optional<double> CameraModel::ground_distance_at_row(double row) const {
  const double below = std::atan((row - cy_) / f_) + pitch_;  // angle below the horizontal
  if (below <= 1e-4) return std::nullopt;
  return c_.z() / std::tan(below);
}

Eigen::Matrix3d CameraModel::ground_to_image() const {
  // p_cam = R (P - C) with P = (X, Y, 0): columns r1, r2 of R and -R C.
  Eigen::Matrix3d m;
  m.col(0) = r_.col(0);
  m.col(1) = r_.col(1);
  m.col(2) = -r_ * c_;
  Eigen::Matrix3d k;
  k << f_, 0, cx_, 0, f_, cy_, 0, 0, 1;
  return k * m;
}

}  // namespace sp::sim
