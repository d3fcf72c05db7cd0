#include "runtime/sim/sim_camera.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstring>

#include "track_sim/rng.h"

namespace sp::rt {

namespace {


void draw_box(cv::Mat& img, const MapToPixel& map, const Pose2& pose, double len_m, double wid_m,
              const cv::Scalar& colour) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  std::vector<cv::Point> pts;
  for (const auto& [a, b] : {std::pair{0.5, 0.5}, {0.5, -0.5}, {-0.5, -0.5}, {-0.5, 0.5}}) {
    const Eigen::Vector2d p(pose.x_m + c * a * len_m - s * b * wid_m, pose.y_m + s * a * len_m + c * b * wid_m);
    pts.push_back(map.pt(p));
  }
  cv::fillConvexPoly(img, pts, colour, cv::LINE_AA);
}

}  // namespace

void draw_dynamic_objects(cv::Mat& img, const MapToPixel& map, const sim::SimSession& session) {
  const sim::World& w = session.world();
  const int arm_px = std::max(2, static_cast<int>(map.px_per_m * 0.25));
  for (std::size_t i = 0; i < w.barrier_count(); ++i) {
    const auto [a, b] = w.barrier_arm(i);
    const bool open = w.barrier_open_fraction(i) > 0.99;
    cv::line(img, map.pt(a), map.pt(b), open ? cv::Scalar(60, 200, 60) : cv::Scalar(40, 40, 230),
             arm_px, cv::LINE_AA);
  }
  const auto& triangles = session.track().spec().triangles;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    if (!w.triangle_present(i)) continue;
    const double s = triangles[i].s_m;
    const Eigen::Vector2d p = session.track().point_at(s, session.track().lane_offset_m(s) + triangles[i].lateral_m);
    cv::circle(img, map.pt(p), std::max(3, static_cast<int>(map.px_per_m * 0.5)), cv::Scalar(0, 110, 255),
               cv::FILLED, cv::LINE_AA);
  }
  const sim::VehicleParams& vp = w.params();
  if (w.lead_present()) draw_box(img, map, w.lead_pose(), vp.length_m, vp.width_m, cv::Scalar(200, 120, 40));
  draw_box(img, map, w.ego().pose, vp.length_m, vp.width_m, cv::Scalar(20, 20, 20));
}

ChaseMapCamera::ChaseMapCamera(const sim::Track& track, ChaseMapCameraConfig config)
    : config_(config), map_(track, sim::MapStyle{config.px_per_m, 30.0, 40.0}) {
  if (config_.noise_sigma <= 0) return;
  cv::RNG rng(config_.seed);
  for (int k = 0; k < kNoiseFields; ++k) {
    for (auto* bank : {&noise_up_, &noise_down_}) {
      cv::Mat n(config_.height_px, config_.width_px, CV_8UC3);
      rng.fill(n, cv::RNG::UNIFORM, 0.0, 2.0 * config_.noise_sigma);
      bank->push_back(n);
    }
  }
}

cv::Point MapToPixel::pt(const Eigen::Vector2d& p) const {
  const cv::Point2f m = map->to_px(p);
  if (affine.empty()) return {cvRound(m.x), cvRound(m.y)};
  const double* a = affine.ptr<double>(0);
  const double* b = affine.ptr<double>(1);
  return {cvRound(a[0] * m.x + a[1] * m.y + a[2]), cvRound(b[0] * m.x + b[1] * m.y + b[2])};
}

cv::Mat ChaseMapCamera::capture(const sim::SimSession& session, std::uint64_t sequence) {
  const Pose2 pose = session.world().ego().pose;
  const cv::Point2f car = map_.to_px(Eigen::Vector2d(pose.x_m, pose.y_m));
  // The map keeps world orientation (y up), so the heading shows at yaw CCW from the right; turn
  // the picture CCW by (90 deg - yaw) to point it up, car at (w/2, ahead_fraction * h).
  const double angle_deg = 90.0 - pose.yaw_rad * 180.0 / 3.141592653589793;
  cv::Mat rot = cv::getRotationMatrix2D(car, angle_deg, 1.0);
  rot.at<double>(0, 2) += config_.width_px / 2.0 - car.x;
  rot.at<double>(1, 2) += config_.ahead_fraction * config_.height_px - car.y;
  cv::Mat frame;
  cv::warpAffine(map_.background(), frame, rot, cv::Size(config_.width_px, config_.height_px), cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar(70, 120, 70));
  // Dynamic objects are drawn after the warp, through the same transform (cheaper than
  // drawing on a copy of the whole map).
  draw_dynamic_objects(frame, MapToPixel{&map_, config_.px_per_m, rot}, session);
  if (!noise_up_.empty()) {
    // Sensor noise: one of a few pre-drawn noise fields, picked by the frame's seed, added and
    // subtracted with saturation (cheap, deterministic, never two equal frames in a row).
    const std::size_t i = sim::mix_seed(config_.seed, sequence) % noise_up_.size();
    cv::add(frame, noise_up_[i], frame);
    cv::subtract(frame, noise_down_[(i + 1 + sequence) % noise_down_.size()], frame);
  }
  return frame;
}


}  // namespace sp::rt
