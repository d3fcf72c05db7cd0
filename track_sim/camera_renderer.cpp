#include "track_sim/camera_renderer.h"
#include "common/fnv1a.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "track_sim/rng.h"

namespace sp::sim {
namespace {

constexpr int kSkylineBins = 1440;  // 0.25 deg
constexpr int kNoiseBankSize = 8;
constexpr int kNoiseMargin_px = 32;  ///< room for the per-frame offset into a bank image

double fog_factor(double distance_m, double density_1pm) { return 1.0 - std::exp(-distance_m * density_1pm); }

std::array<double, 3> mix(const std::array<double, 3>& a, const std::array<double, 3>& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

/// Sutherland-Hodgman against the plane z = near (camera frame).
std::vector<Eigen::Vector3d> clip_near(const std::vector<Eigen::Vector3d>& in, double near_m) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const bool ia = a.z() >= near_m, ib = b.z() >= near_m;
    if (ia) out.push_back(a);
    if (ia != ib) out.push_back(a + (b - a) * ((near_m - a.z()) / (b.z() - a.z())));
  }
  return out;
}

}  // namespace

CameraRenderer::CameraRenderer(const Track& track, CameraConfig config)
    : track_(track), config_(config), ground_(track), static_meshes_(build_static_meshes(track)) {
  if (const std::string e = config_.validate(); !e.empty()) throw std::invalid_argument(e);
  // The distant background: tree clumps with a few buildings, fixed per track name.
  Rng rng(mix_seed(fnv1a(track.name()), 0xB6));
  skyline_deg_.assign(kSkylineBins, 0.0);
  skyline_kind_.assign(kSkylineBins, 0);
  for (int i = 0; i < kSkylineBins;) {
    const bool building = rng.bernoulli(0.18);
    const int w = building ? rng.uniform_int(8, 30) : rng.uniform_int(3, 14);
    const double top = building ? rng.uniform(1.2, 3.5) : rng.uniform(1.5, 4.0);
    for (int k = 0; k < w && i < kSkylineBins; ++k, ++i) {
      const double x = (k + 0.5) / w;
      skyline_deg_[static_cast<std::size_t>(i)] = building ? top : top * std::sqrt(std::max(0.0, 1.0 - std::pow(2 * x - 1, 2))) + 0.8;
      skyline_kind_[static_cast<std::size_t>(i)] = building ? 1 : 0;
    }
  }
  set_appearance(Appearance::neutral());
}

void CameraRenderer::set_appearance(const Appearance& a) {
  if (const std::string e = a.validate(); !e.empty()) throw std::invalid_argument("appearance: " + e);
  appearance_ = a;
  const double el = deg_to_rad(a.sun_elevation_deg), az = deg_to_rad(a.sun_azimuth_deg);
  sun_dir_ = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const double low = std::clamp((30.0 - a.sun_elevation_deg) / 22.0, 0.0, 1.0);
  const double grey = a.weather == Weather::Clear ? 0.0 : a.weather == Weather::Wet ? 0.5 : 0.8;
  zenith_bgr_ = mix(mix({215, 150, 85}, {170, 130, 110}, low), {170, 168, 165}, grey);
  haze_bgr_ = mix(mix({230, 215, 200}, {170, 190, 225}, low), {195, 195, 192}, grey);
  noise_bank_.clear();
  if (a.noise_sigma > 0.0) {
    cv::RNG rng(mix_seed(a.seed, 0x401Eull));
    for (int i = 0; i < kNoiseBankSize; ++i) {
      cv::Mat n(config_.height_px + kNoiseMargin_px, config_.width_px + kNoiseMargin_px, CV_16SC3);
      rng.fill(n, cv::RNG::NORMAL, 0.0, a.noise_sigma);
      noise_bank_.push_back(std::move(n));
    }
  }
}

void CameraRenderer::draw_sky(cv::Mat& img, const CameraModel& cam) const {
  const double hr = cam.horizon_row();
  const int last = std::min(img.rows, static_cast<int>(std::ceil(hr)) + 1);
  const double gain = appearance_.sun_brightness;
  for (int r = 0; r < last; ++r) {
    const double up = std::clamp((hr - r) / (0.9 * cam.cy()), 0.0, 1.0);
    const auto c = mix(haze_bgr_, zenith_bgr_, std::sqrt(up));
    img.row(r).setTo(cv::Scalar(c[0] * gain, c[1] * gain, c[2] * gain));
  }
  // Background band above the horizon: trees (dark green) and buildings (grey).
  const double fog = std::clamp(0.35 + 60.0 * appearance_.haze_density_1pm, 0.0, 0.92);
  const auto tree = mix({45, 75, 50}, haze_bgr_, fog), bld = mix({120, 125, 135}, haze_bgr_, fog);
  for (int u = 0; u < img.cols; ++u) {
    const double az = rad_to_deg(cam.yaw_rad() + std::atan2(cam.cx() - u - 0.5, cam.focal_px()));
    int bin = static_cast<int>(std::floor(az * 4.0)) % kSkylineBins;
    if (bin < 0) bin += kSkylineBins;
    const double top_deg = skyline_deg_[static_cast<std::size_t>(bin)];
    const int top = static_cast<int>(std::floor(cam.cy() - cam.focal_px() * std::tan(deg_to_rad(top_deg) - cam.pitch_rad())));
    const auto& c = skyline_kind_[static_cast<std::size_t>(bin)] ? bld : tree;
    const cv::Scalar s(c[0] * gain, c[1] * gain, c[2] * gain);
    for (int r = std::max(0, top); r < last; ++r) img.at<cv::Vec3b>(r, u) = cv::Vec3b(cv::saturate_cast<uchar>(s[0]), cv::saturate_cast<uchar>(s[1]), cv::saturate_cast<uchar>(s[2]));
  }
}

void CameraRenderer::shade_ground(const cv::Mat& g, cv::Mat& img, const CameraModel& cam, int row0) const {
  const Appearance& a = appearance_;
  const double amb = 1.0 - a.shadow_strength;
  const double light = a.sun_brightness * (amb + (1.0 - amb) * 1.25 * std::max(0.0, sun_dir_.z()));
  const double grass_g = 1.0 + 0.12 * a.grass_hue_shift, grass_r = 1.0 - 0.15 * a.grass_hue_shift;
  const double wet_dark = 1.0 - 0.4 * a.wetness;
  for (int r = row0; r < img.rows; ++r) {
    const double d = cam.ground_distance_at_row(r + 0.5).value_or(1e4);
    const double fog = fog_factor(d, a.haze_density_1pm);
    // Wet asphalt mirrors the sky, more at grazing angles (a Fresnel-like rise with distance).
    const double refl = a.wetness * std::clamp(0.15 + d / 60.0, 0.0, 0.7);
    const cv::Vec4b* src = g.ptr<cv::Vec4b>(r);
    cv::Vec3b* dst = img.ptr<cv::Vec3b>(r);
    for (int u = 0; u < img.cols; ++u) {
      const cv::Vec4b t = src[u];
      const double paved = std::min(1.0, t[3] / 100.0);
      double b = t[0] * light, gg = t[1] * light, rr = t[2] * light;
      const double gm = 1.0 + (grass_g - 1.0) * (1.0 - paved), rm = 1.0 + (grass_r - 1.0) * (1.0 - paved);
      gg *= gm;
      rr *= rm;
      const double wd = 1.0 + (wet_dark - 1.0) * paved, rf = refl * paved;
      b = b * wd * (1 - rf) + haze_bgr_[0] * a.sun_brightness * rf;
      gg = gg * wd * (1 - rf) + haze_bgr_[1] * a.sun_brightness * rf;
      rr = rr * wd * (1 - rf) + haze_bgr_[2] * a.sun_brightness * rf;
      dst[u] = cv::Vec3b(cv::saturate_cast<uchar>(b + (haze_bgr_[0] * a.sun_brightness - b) * fog),
                         cv::saturate_cast<uchar>(gg + (haze_bgr_[1] * a.sun_brightness - gg) * fog),
                         cv::saturate_cast<uchar>(rr + (haze_bgr_[2] * a.sun_brightness - rr) * fog));
    }
  }
}

void CameraRenderer::draw_shadows(cv::Mat& img, const CameraModel& cam, const std::vector<const Mesh*>& meshes) const {
  if (appearance_.shadow_strength < 0.02 || sun_dir_.z() <= 0.05) return;
  const Eigen::Vector2d shift = -Eigen::Vector2d(sun_dir_.x(), sun_dir_.y()) / sun_dir_.z();
  cv::Mat mask;
  for (const Mesh* m : meshes) {
    if (m->footprint.empty()) continue;
    std::vector<cv::Point2f> hull_in;
    for (const auto& p : m->footprint)
      for (double k : {0.0, 1.0}) {
        const Eigen::Vector2d q = p + shift * (m->height_m * k * 0.9);
        hull_in.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
      }
    std::vector<cv::Point2f> hull;
    cv::convexHull(hull_in, hull);
    std::vector<Eigen::Vector3d> pc;
    for (const auto& q : hull) pc.push_back(cam.to_camera({q.x, q.y, 0.0}));
    pc = clip_near(pc, config_.near_m);
    if (pc.size() < 3) continue;
    std::vector<cv::Point> px;
    for (const auto& p : pc) {
      const Eigen::Vector2d uv = cam.project(p);
      px.emplace_back(static_cast<int>(std::lround(uv.x() * 8)), static_cast<int>(std::lround(uv.y() * 8)));
    }
    if (mask.empty()) mask = cv::Mat::zeros(img.size(), CV_8U);
    cv::fillConvexPoly(mask, px, cv::Scalar(255), cv::LINE_AA, 3);
  }
  if (mask.empty()) return;
  cv::Mat dark;
  img.convertTo(dark, -1, 1.0 - 0.8 * appearance_.shadow_strength);
  dark.copyTo(img, mask);
}

void CameraRenderer::draw_faces(cv::Mat& img, const CameraModel& cam, const std::vector<const Mesh*>& meshes) const {
  struct Item {
    double depth;
    const Face* face;
    const Mesh* mesh;
  };
  std::vector<Item> items;
  const Eigen::Vector3d& eye = cam.position();
  for (const Mesh* m : meshes)
    for (const Face& f : m->faces) {
      const double facing = f.normal.dot(eye - f.pts[0]);
      if (facing <= 0.0 && !f.two_sided) continue;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& p : f.pts) c += p;
      c /= static_cast<double>(f.pts.size());
      items.push_back({cam.to_camera(c).z() - f.depth_bias_m, &f, m});
    }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth > b.depth; });
  const Appearance& a = appearance_;
  const double amb = 1.0 - a.shadow_strength;
  for (const Item& it : items) {
    const Face& f = *it.face;
    std::vector<Eigen::Vector3d> pc;
    for (const auto& p : f.pts) pc.push_back(cam.to_camera(p));
    pc = clip_near(pc, config_.near_m);
    if (pc.size() < 3) continue;
    std::vector<cv::Point> px;
    for (const auto& p : pc) {
      const Eigen::Vector2d uv = cam.project(p);
      px.emplace_back(static_cast<int>(std::lround(std::clamp(uv.x(), -1e4, 1e4) * 8)),
                      static_cast<int>(std::lround(std::clamp(uv.y(), -1e4, 1e4) * 8)));
    }
    Eigen::Vector3d n = f.normal;
    if (n.dot(eye - f.pts[0]) < 0.0) n = -n;
    const double lit = f.emissive ? 1.0 / std::max(0.3, a.sun_brightness)
                                  : amb + (1.0 - amb) * 1.25 * std::max(0.0, n.dot(sun_dir_));
    const double fog = fog_factor(std::max(0.0, it.depth), a.haze_density_1pm);
    cv::Scalar col;
    for (int c = 0; c < 3; ++c) {
      const double v = f.bgr[static_cast<std::size_t>(c)] * lit * a.sun_brightness;
      col[c] = v + (haze_bgr_[static_cast<std::size_t>(c)] * a.sun_brightness - v) * fog;
    }
    cv::fillConvexPoly(img, px, col, cv::LINE_AA, 3);
    // STOP lettering on the red octagon, once it is big enough to read.
    if (it.mesh->stop_text && f.depth_bias_m > 0.0 && f.bgr[2] > 150 && f.bgr[1] < 60) {
      const auto& [c, u, up] = *it.mesh->stop_text;
      const Eigen::Vector3d pcn = cam.to_camera(c);
      if (pcn.z() > config_.near_m) {
        const Eigen::Vector2d uv = cam.project(pcn);
        const double r_px = cam.focal_px() * 0.4 / pcn.z();
        if (r_px >= 6.0) {
          const double scale = r_px / 30.0;
          int base = 0;
          const cv::Size sz = cv::getTextSize("STOP", cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
          cv::putText(img, "STOP", cv::Point(static_cast<int>(uv.x() - sz.width / 2.0), static_cast<int>(uv.y() + sz.height / 2.0)),
                      cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(235, 235, 235) * (0.5 + 0.5 * a.sun_brightness), 1, cv::LINE_AA);
        }
      }
      (void)u;
      (void)up;
    }
  }
}

void CameraRenderer::apply_sensor(cv::Mat& img, std::uint64_t frame) const {
  const Appearance& a = appearance_;
  cv::RNG rng(mix_seed(a.seed, frame * 2 + 1));
  if (a.rain_streaks > 0) {
    cv::Mat layer = img.clone();
    for (int i = 0; i < a.rain_streaks; ++i) {
      const cv::Point p0(rng.uniform(0, img.cols), rng.uniform(0, img.rows));
      const int len = rng.uniform(6, 22);
      cv::line(layer, p0, p0 + cv::Point(len / 5, len), cv::Scalar(215, 215, 215), 1, cv::LINE_AA);
    }
    cv::addWeighted(img, 0.55, layer, 0.45, 0.0, img);
  }
  img.convertTo(img, -1, a.exposure * a.sun_tint_bgr[1], 0.0);  // exposure (green channel reference)
  if (a.sun_tint_bgr[0] != a.sun_tint_bgr[1] || a.sun_tint_bgr[2] != a.sun_tint_bgr[1])
    cv::multiply(img, cv::Scalar(a.sun_tint_bgr[0] / a.sun_tint_bgr[1], 1.0, a.sun_tint_bgr[2] / a.sun_tint_bgr[1]), img);
  if (!noise_bank_.empty()) {
    const cv::Mat& bank = noise_bank_[static_cast<std::size_t>(rng.uniform(0, kNoiseBankSize))];
    const cv::Rect roi(rng.uniform(0, kNoiseMargin_px), rng.uniform(0, kNoiseMargin_px), img.cols, img.rows);
    cv::Mat wide;
    img.convertTo(wide, CV_16SC3);
    wide += bank(roi);
    wide.convertTo(img, CV_8UC3);
  }
}

cv::Mat CameraRenderer::render(const Pose2& pose, const SceneState& scene, std::uint64_t frame) const {
  Rng jitter(mix_seed(appearance_.seed, frame * 2));
  const double pitch = deg_to_rad(config_.pitch_deg + jitter.normal(0.0, appearance_.pitch_jitter_deg));
  const CameraModel cam(config_, pose, pitch);
  cv::Mat img(config_.height_px, config_.width_px, CV_8UC3);
  draw_sky(img, cam);
  const int row0 = std::clamp(static_cast<int>(std::floor(cam.horizon_row())) + 1, 0, img.rows);
  cv::Mat ground(img.size(), CV_8UC4);
  ground_.warp(cam, row0, ground);
  shade_ground(ground, img, cam, row0);
  const std::vector<Mesh> dynamic = build_dynamic_meshes(scene, appearance_.lead_colour_bgr);
  std::vector<const Mesh*> visible;
  const Eigen::Vector3d eye = cam.position();
  const double half_fov = std::atan(cam.cx() / cam.focal_px()) + 0.05;
  auto consider = [&](const Mesh& m) {
    const Eigen::Vector3d pc = cam.to_camera(m.centre);
    if (pc.z() < -m.radius_m || (m.centre - eye).norm() > config_.far_m + m.radius_m) return;
    if (std::abs(pc.x()) - m.radius_m > std::tan(half_fov) * std::max(pc.z(), 0.0) + m.radius_m) return;
    visible.push_back(&m);
  };
  for (const Mesh& m : static_meshes_) consider(m);
  for (const Mesh& m : dynamic) consider(m);
  draw_shadows(img, cam, visible);
  draw_faces(img, cam, visible);
  apply_sensor(img, frame);
  return img;
}

cv::Mat CameraRenderer::render(const World& world, std::uint64_t frame) const {
  return render(world.ego().pose, capture_scene(world, track_), frame);
}

}  // namespace sp::sim
