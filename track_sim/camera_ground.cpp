#include "track_sim/camera_ground.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace sp::sim {
namespace {

constexpr int kShift = 3;  // fixed-point sub-pixel bits for cv drawing
const cv::Scalar kGrassBase(62, 128, 78, kMatGrass);
const cv::Scalar kGrassArea(52, 112, 70, kMatGrass);
const cv::Scalar kAsphalt(88, 88, 90, kMatAsphalt);
const cv::Scalar kParking(112, 112, 108, kMatParking);
const cv::Scalar kWhite(225, 228, 228, kMatMarking);
const cv::Scalar kLaneLine(200, 215, 220, kMatMarking);
const cv::Scalar kDark(30, 30, 30, kMatMarking);

}  // namespace

GroundTexture::GroundTexture(const Track& track, double px_per_m, double margin_m) : ppm_(px_per_m) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  for (const auto& p : track.centreline().points()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (const auto& a : track.areas())
    for (const auto& p : a.corners) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  lo -= Eigen::Vector2d::Constant(margin_m);
  hi += Eigen::Vector2d::Constant(margin_m);
  origin_ = {lo.x(), hi.y()};
  const int w = static_cast<int>(std::ceil((hi.x() - lo.x()) * ppm_));
  const int h = static_cast<int>(std::ceil((hi.y() - lo.y()) * ppm_));
  levels_.emplace_back(h, w, CV_8UC4, kGrassBase);
  draw(track);
  for (int k = 0; k < 2; ++k) {
    cv::Mat a, b;
    cv::pyrDown(levels_.back(), a);
    cv::pyrDown(a, b);
    levels_.push_back(b);
  }
}

cv::Point GroundTexture::to_px(const Eigen::Vector2d& p) const {
  const double s = (1 << kShift) * ppm_;
  return {static_cast<int>(std::lround((p.x() - origin_.x()) * s)),
          static_cast<int>(std::lround((origin_.y() - p.y()) * s))};
}

void GroundTexture::draw(const Track& track) {
  cv::Mat& img = levels_.front();
  cv::RNG rng(0x5EED);  // fixed: the texture is part of the track, not of the appearance
  // Grass: low-frequency patches + blades.
  {
    cv::Mat lowf(img.rows / 40 + 2, img.cols / 40 + 2, CV_32F), big, fine(img.size(), CV_32F);
    rng.fill(lowf, cv::RNG::NORMAL, 0.0, 10.0);
    cv::resize(lowf, big, img.size(), 0, 0, cv::INTER_CUBIC);
    rng.fill(fine, cv::RNG::NORMAL, 0.0, 7.0);
    cv::Mat n = big + fine;
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    for (int c = 0; c < 3; ++c) {
      cv::Mat f;
      ch[static_cast<std::size_t>(c)].convertTo(f, CV_32F);
      f += n * (c == 1 ? 1.0 : 0.6);
      f.convertTo(ch[static_cast<std::size_t>(c)], CV_8U);
    }
    cv::merge(ch, img);
  }
  auto poly = [&](const std::vector<Eigen::Vector2d>& pts, const cv::Scalar& colour) {
    std::vector<cv::Point> px;
    for (const auto& p : pts) px.push_back(to_px(p));
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{px}, colour, cv::LINE_AA, kShift);
  };
  auto line = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& colour, double width_m) {
    cv::line(img, to_px(a), to_px(b), colour, std::max(1, static_cast<int>(std::lround(width_m * ppm_))),
             cv::LINE_AA, kShift);
  };
  for (const AreaPolygon& a : track.areas()) poly(a.corners, a.kind == AreaSpec::Kind::Parking ? kParking : kGrassArea);
  // Asphalt as quads between successive cross-sections, then grain.
  const double len = track.length_m(), ds = 0.5;
  cv::Mat paved_mask(img.size(), CV_8U, cv::Scalar(0));
  for (double s = 0; s < len; s += ds) {
    const RoadBounds a = track.road_bounds(s), b = track.road_bounds(s + ds);
    poly({track.point_at(s, a.right_m), track.point_at(s, a.left_m), track.point_at(s + ds + 0.05, b.left_m),
          track.point_at(s + ds + 0.05, b.right_m)},
         kAsphalt);
  }
  {
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    cv::Mat paved = ch[3] >= kMatAsphalt;
    cv::Mat grain(img.size(), CV_16S);
    rng.fill(grain, cv::RNG::NORMAL, 0.0, 9.0);
    for (int c = 0; c < 3; ++c) {
      cv::Mat f;
      ch[static_cast<std::size_t>(c)].convertTo(f, CV_16S);
      cv::add(f, grain, f, paved);
      f.convertTo(ch[static_cast<std::size_t>(c)], CV_8U);
    }
    cv::merge(ch, img);
  }
  // Parking bay lines: across the area every 2.5 m, plus its front line.
  for (const AreaPolygon& a : track.areas()) {
    if (a.kind != AreaSpec::Kind::Parking) continue;
    const std::size_t n = a.corners.size() / 2;
    for (std::size_t i = 0; i + 1 < n; ++i) line(a.corners[i], a.corners[i + 1], kWhite, 0.12);
    for (std::size_t i = 0; i < n; i += 5) line(a.corners[i], a.corners[a.corners.size() - 1 - i], kWhite, 0.12);
  }
  // Edge lines and the driven lane's dashed line (2 m on, 2 m off).
  for (double s = 0; s < len; s += ds) {
    const RoadBounds a = track.road_bounds(s), b = track.road_bounds(s + ds);
    line(track.point_at(s, a.left_m - 0.15), track.point_at(s + ds, b.left_m - 0.15), kWhite, 0.15);
    line(track.point_at(s, a.right_m + 0.15), track.point_at(s + ds, b.right_m + 0.15), kWhite, 0.15);
    if (std::fmod(s, 4.0) < 2.0) line(track.lane_point(s), track.lane_point(s + ds), kLaneLine, 0.12);
  }
  // Start/finish chequered strip.
  const RoadBounds rb = track.road_bounds(0.0);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 2; ++j) {
      const double l0 = rb.right_m + (rb.left_m - rb.right_m) * i / 8.0;
      const double l1 = rb.right_m + (rb.left_m - rb.right_m) * (i + 1) / 8.0;
      poly({track.point_at(0.4 * j, l0), track.point_at(0.4 * j, l1), track.point_at(0.4 * (j + 1), l1),
            track.point_at(0.4 * (j + 1), l0)},
           (i + j) % 2 ? kWhite : kDark);
    }
}

void GroundTexture::warp(const CameraModel& cam, int row0, cv::Mat& out) const {
  if (row0 >= out.rows) return;
  const Eigen::Matrix3d g2i = cam.ground_to_image();
  // Distance bands per mip level: < 10 m level 0, 10..35 m level 1, beyond level 2.
  auto row_at = [&](double d_m) {
    const double below = std::atan(cam.position().z() / d_m) - cam.pitch_rad();
    return static_cast<int>(std::floor(cam.cy() + cam.focal_px() * std::tan(below)));
  };
  const int r2 = std::clamp(row_at(35.0), row0, out.rows);
  const int r1 = std::clamp(row_at(10.0), r2, out.rows);
  const int bands[4] = {row0, r2, r1, out.rows};
  for (int level = 2; level >= 0; --level) {
    const int top = bands[2 - level], bottom = bands[3 - level];
    if (bottom <= top) continue;
    const double ppm = ppm_ / std::pow(4.0, level);
    Eigen::Matrix3d a;  // texel (u, v, 1) -> ground (X, Y, 1)
    a << 1.0 / ppm, 0, origin_.x(), 0, -1.0 / ppm, origin_.y(), 0, 0, 1;
    Eigen::Matrix3d t;
    t << 1, 0, 0, 0, 1, -top, 0, 0, 1;
    const Eigen::Matrix3d h = t * g2i * a;
    cv::Mat hm(3, 3, CV_64F);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) hm.at<double>(i, j) = h(i, j);
    cv::Mat roi = out.rowRange(top, bottom);
    cv::warpPerspective(levels_[static_cast<std::size_t>(level)], roi, hm, roi.size(), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT, kGrassBase);
  }
}

}  // namespace sp::sim
