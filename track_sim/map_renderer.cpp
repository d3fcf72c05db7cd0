#include "track_sim/map_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace sp::sim {
namespace {

const cv::Scalar kGrass(60, 130, 70);
const cv::Scalar kGrassArea(45, 110, 55);
const cv::Scalar kAsphalt(90, 90, 92);
const cv::Scalar kParking(120, 118, 110);
const cv::Scalar kWhite(240, 240, 240);
const cv::Scalar kYellow(40, 200, 230);
const cv::Scalar kCone(0, 120, 255);
const cv::Scalar kJersey(200, 200, 195);
const cv::Scalar kRed(30, 30, 210);

}  // namespace

cv::Scalar speed_colour(double speed_kph, double max_kph) {
  const double x = std::clamp(speed_kph / std::max(max_kph, 1.0), 0.0, 1.0);
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(x * 255)));
  cv::Mat out;
  cv::applyColorMap(one, out, cv::COLORMAP_TURBO);
  const cv::Vec3b c = out.at<cv::Vec3b>(0, 0);
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

MapRenderer::MapRenderer(const Track& track, MapStyle style) : track_(track), style_(style) {
  min_ = Eigen::Vector2d::Constant(1e9);
  max_ = Eigen::Vector2d::Constant(-1e9);
  for (const Eigen::Vector2d& p : track_.centreline().points()) {
    min_ = min_.cwiseMin(p);
    max_ = max_.cwiseMax(p);
  }
  for (const AreaPolygon& a : track_.areas())
    for (const Eigen::Vector2d& p : a.corners) {
      min_ = min_.cwiseMin(p);
      max_ = max_.cwiseMax(p);
    }
  min_ -= Eigen::Vector2d::Constant(style_.margin_m);
  max_ += Eigen::Vector2d::Constant(style_.margin_m);
  const int w = static_cast<int>((max_.x() - min_.x()) * style_.px_per_m);
  const int h = static_cast<int>((max_.y() - min_.y()) * style_.px_per_m) + 60;  // + legend band
  background_ = cv::Mat(h, w, CV_8UC3, kGrass);
  draw_track(background_);
}

cv::Point2f MapRenderer::to_px(const Eigen::Vector2d& p) const {
  return {static_cast<float>((p.x() - min_.x()) * style_.px_per_m),
          static_cast<float>((max_.y() - p.y()) * style_.px_per_m)};
}

void MapRenderer::draw_track(cv::Mat& img) const {
  auto poly = [&](const std::vector<Eigen::Vector2d>& pts, const cv::Scalar& colour) {
    std::vector<cv::Point> px;
    for (const auto& p : pts) px.push_back(to_px(p));
    cv::fillPoly(img, std::vector<std::vector<cv::Point>>{px}, colour, cv::LINE_AA);
  };
  for (const AreaPolygon& a : track_.areas()) {
    poly(a.corners, a.kind == AreaSpec::Kind::Parking ? kParking : kGrassArea);
    if (a.kind == AreaSpec::Kind::Parking) {
      // Parking bay lines, every 2.5 m along the near edge.
      const std::size_t n = a.corners.size() / 2;
      for (std::size_t i = 0; i + 1 < n; i += 3)
        cv::line(img, to_px(a.corners[i]), to_px(a.corners[a.corners.size() - 1 - i]), kWhite, 1, cv::LINE_AA);
    }
  }
  // Asphalt as quads between successive cross-sections.
  const Path& c = track_.centreline();
  const double ds = 0.5;
  for (double s = 0; s < c.length_m(); s += ds) {
    const RoadBounds a = track_.road_bounds(s), b = track_.road_bounds(s + ds);
    poly({track_.point_at(s, a.right_m), track_.point_at(s, a.left_m),
          track_.point_at(s + ds + 0.05, b.left_m), track_.point_at(s + ds + 0.05, b.right_m)},
         kAsphalt);
  }
  const int thick = std::max(1, static_cast<int>(style_.px_per_m * 0.15));
  for (double s = 0; s < c.length_m(); s += ds) {
    const RoadBounds a = track_.road_bounds(s), b = track_.road_bounds(s + ds);
    cv::line(img, to_px(track_.point_at(s, a.left_m)), to_px(track_.point_at(s + ds, b.left_m)), kWhite, thick, cv::LINE_AA);
    cv::line(img, to_px(track_.point_at(s, a.right_m)), to_px(track_.point_at(s + ds, b.right_m)), kWhite, thick, cv::LINE_AA);
    if (std::fmod(s, 4.0) < 2.0)
      cv::line(img, to_px(track_.lane_point(s)), to_px(track_.lane_point(s + ds)), kYellow, 1, cv::LINE_AA);
  }
  // Start/finish: a chequered strip across the road.
  {
    const RoadBounds rb = track_.road_bounds(0.0);
    const int n = 8;
    for (int i = 0; i < n; ++i) {
      const double l0 = rb.right_m + (rb.left_m - rb.right_m) * i / n;
      const double l1 = rb.right_m + (rb.left_m - rb.right_m) * (i + 1) / n;
      poly({track_.point_at(0.0, l0), track_.point_at(0.0, l1), track_.point_at(0.8, l1),
            track_.point_at(0.8, l0)},
           i % 2 ? kWhite : cv::Scalar(20, 20, 20));
    }
  }
  for (double s : track_.checkpoint_s()) {
    const RoadBounds rb = track_.road_bounds(s);
    cv::line(img, to_px(track_.point_at(s, rb.left_m + 0.8)), to_px(track_.point_at(s, rb.left_m + 1.6)),
             cv::Scalar(255, 200, 0), 2, cv::LINE_AA);
  }
  for (const JerseyBlock& j : track_.jersey_blocks()) {
    const cv::RotatedRect r(to_px(j.centre),
                            cv::Size2f(static_cast<float>(j.length_m * style_.px_per_m),
                                       static_cast<float>(j.width_m * style_.px_per_m)),
                            static_cast<float>(-rad_to_deg(j.heading_rad)));
    cv::Point2f v[4];
    r.points(v);
    std::vector<cv::Point> pts(v, v + 4);
    cv::fillConvexPoly(img, pts, kJersey, cv::LINE_AA);
    cv::polylines(img, pts, true, cv::Scalar(120, 120, 120), 1, cv::LINE_AA);
  }
  for (const Eigen::Vector2d& p : track_.cones())
    cv::circle(img, to_px(p), std::max(2, static_cast<int>(style_.px_per_m * 0.25)), kCone, cv::FILLED, cv::LINE_AA);
  for (const BarrierSpec& b : track_.spec().barriers) {
    const double sign = b.pivot_side == Side::Left ? 1.0 : -1.0;
    const RoadBounds rb = track_.road_bounds(b.s_m);
    const Eigen::Vector2d pivot = track_.point_at(b.s_m, (sign > 0 ? rb.left_m : rb.right_m) + sign * 0.4);
    const Eigen::Vector2d tip = track_.point_at(b.s_m, (sign > 0 ? rb.right_m : rb.left_m) - sign * 0.4);
    // Closed position drawn dashed red/white (the arm's state is shown on run pictures).
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector2d a = pivot + (tip - pivot) * (i / 8.0), e = pivot + (tip - pivot) * ((i + 1) / 8.0);
      cv::line(img, to_px(a), to_px(e), i % 2 ? kWhite : kRed, thick + 1, cv::LINE_AA);
    }
    // Stop sign: a red octagon on the post.
    std::vector<cv::Point> oct;
    const cv::Point2f c0 = to_px(pivot + sign * 1.0 * track_.centreline().normal_at(b.s_m));
    const double r = style_.px_per_m * 0.8;
    for (int k = 0; k < 8; ++k) {
      const double a = kPi / 8 + k * kPi / 4;
      oct.emplace_back(static_cast<int>(c0.x + r * std::cos(a)), static_cast<int>(c0.y + r * std::sin(a)));
    }
    cv::fillConvexPoly(img, oct, kRed, cv::LINE_AA);
    cv::putText(img, "STOP", c0 + cv::Point2f(-static_cast<float>(r) * 0.9f, static_cast<float>(r) * 0.3f),
                cv::FONT_HERSHEY_PLAIN, 0.6, kWhite, 1, cv::LINE_AA);
  }
  for (const TriangleSpec& t : track_.spec().triangles) {
    const cv::Point2f c0 = to_px(track_.point_at(t.s_m, t.lateral_m));
    const float r = static_cast<float>(style_.px_per_m * 0.6);
    std::vector<cv::Point> tri = {c0 + cv::Point2f(0, -r), c0 + cv::Point2f(0.87f * r, 0.5f * r),
                                  c0 + cv::Point2f(-0.87f * r, 0.5f * r)};
    cv::polylines(img, tri, true, kRed, 2, cv::LINE_AA);
  }
}

cv::Mat MapRenderer::render(const std::vector<TrajectorySample>& trajectory,
                            const std::string& title) const {
  cv::Mat img = background_.clone();
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const TrajectorySample& a = trajectory[i - 1];
    const TrajectorySample& b = trajectory[i];
    if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > 5.0) continue;  // a reset, not a path
    cv::line(img, to_px({a.x_m, a.y_m}), to_px({b.x_m, b.y_m}),
             speed_colour(mps_to_kph(b.speed_mps), style_.max_speed_kph), 2, cv::LINE_AA);
  }
  // Legend band: title, colour bar, scale bar.
  const int band_y = img.rows - 60;
  cv::rectangle(img, cv::Rect(0, band_y, img.cols, 60), cv::Scalar(30, 30, 30), cv::FILLED);
  cv::putText(img, title, {10, band_y + 22}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kWhite, 1, cv::LINE_AA);
  const int bar_x = img.cols - 360, bar_w = 300;
  for (int i = 0; i < bar_w; ++i)
    cv::line(img, {bar_x + i, band_y + 10}, {bar_x + i, band_y + 26},
             speed_colour(style_.max_speed_kph * i / bar_w, style_.max_speed_kph));
  for (int k = 0; k <= 4; ++k) {
    const int x = bar_x + bar_w * k / 4;
    cv::putText(img, std::to_string(static_cast<int>(style_.max_speed_kph * k / 4)), {x - 8, band_y + 44},
                cv::FONT_HERSHEY_PLAIN, 1.0, kWhite, 1, cv::LINE_AA);
  }
  cv::putText(img, "kph", {bar_x + bar_w + 5, band_y + 24}, cv::FONT_HERSHEY_PLAIN, 1.0, kWhite, 1, cv::LINE_AA);
  const int ten_m = static_cast<int>(10 * style_.px_per_m);
  cv::line(img, {10, band_y + 45}, {10 + ten_m, band_y + 45}, kWhite, 2);
  cv::putText(img, "10 m", {16 + ten_m, band_y + 50}, cv::FONT_HERSHEY_PLAIN, 1.0, kWhite, 1, cv::LINE_AA);
  return img;
}

}  // namespace sp::sim
