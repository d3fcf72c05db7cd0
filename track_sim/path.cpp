#include "track_sim/path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sp::sim {
namespace {

double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

Path::Path(const std::vector<Eigen::Vector2d>& points, bool closed, double ds_m)
    : ds_m_(ds_m), closed_(closed) {
  if (points.size() < 2) throw std::invalid_argument("Path needs at least two points");
  if (!(ds_m > 0)) throw std::invalid_argument("Path sample step must be > 0");

  // Cumulative length of the input polyline (closing segment included for loops).
  std::vector<Eigen::Vector2d> in = points;
  if (closed && (in.front() - in.back()).norm() > 1e-9) in.push_back(in.front());
  if (closed && (in.front() - in.back()).norm() <= 1e-9) in.back() = in.front();
  std::vector<double> cum(in.size(), 0.0);
  for (std::size_t i = 1; i < in.size(); ++i) cum[i] = cum[i - 1] + (in[i] - in[i - 1]).norm();
  const double total = cum.back();
  if (!(total > ds_m)) throw std::invalid_argument("Path is shorter than its sample step");

  // Uniform resampling; the step is adjusted so that a loop closes exactly.
  const auto n = static_cast<std::size_t>(std::round(total / ds_m));
  ds_m_ = total / static_cast<double>(n);
  length_m_ = total;
  const std::size_t count = closed ? n : n + 1;
  pts_.reserve(count);
  std::size_t j = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = std::min(total, static_cast<double>(k) * ds_m_);
    while (j + 2 < cum.size() && cum[j + 1] < s) ++j;
    const double seg = cum[j + 1] - cum[j];
    const double t = seg > 0 ? (s - cum[j]) / seg : 0.0;
    pts_.push_back(in[j] + t * (in[j + 1] - in[j]));
  }

  // Heading by central differences; curvature as d(heading)/ds, also centred.
  const std::size_t m = pts_.size();
  heading_.resize(m);
  curvature_.resize(m);
  auto at = [&](std::ptrdiff_t i) -> const Eigen::Vector2d& {
    if (closed_) return pts_[static_cast<std::size_t>((i % static_cast<std::ptrdiff_t>(m) + m) % m)];
    return pts_[static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, m - 1))];
  };
  for (std::size_t i = 0; i < m; ++i) {
    const auto ii = static_cast<std::ptrdiff_t>(i);
    const Eigen::Vector2d d = at(ii + 1) - at(ii - 1);
    heading_[i] = std::atan2(d.y(), d.x());
  }
  // Menger curvature of three samples kStencil apart: exact on circular arcs, and wide enough
  // (about 1 m) not to see the kinks of a finely polygonised input.
  constexpr std::ptrdiff_t kStencil = 4;
  for (std::size_t i = 0; i < m; ++i) {
    const auto ii = static_cast<std::ptrdiff_t>(i);
    const Eigen::Vector2d a = at(ii - kStencil), b = at(ii), c = at(ii + kStencil);
    const double cross = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
    const double denom = (b - a).norm() * (c - b).norm() * (c - a).norm();
    curvature_[i] = denom > 1e-12 ? 2.0 * cross / denom : 0.0;
  }
}

double Path::wrap(double s_m) const {
  if (closed_) {
    double w = std::fmod(s_m, length_m_);
    return w < 0 ? w + length_m_ : w;
  }
  return std::clamp(s_m, 0.0, length_m_);
}

std::size_t Path::index_of(double s_m, double& frac) const {
  const double s = wrap(s_m) / ds_m_;
  auto i = static_cast<std::size_t>(std::floor(s));
  frac = s - static_cast<double>(i);
  if (i >= pts_.size()) {
    i = closed_ ? 0 : pts_.size() - 1;
    frac = 0.0;
  }
  if (!closed_ && i == pts_.size() - 1) frac = 0.0;
  return i;
}

Eigen::Vector2d Path::point_at(double s_m) const {
  double f = 0.0;
  const std::size_t i = index_of(s_m, f);
  const std::size_t k = (i + 1) % pts_.size();
  return pts_[i] + f * (pts_[k] - pts_[i]);
}

double Path::heading_at(double s_m) const {
  double f = 0.0;
  const std::size_t i = index_of(s_m, f);
  const std::size_t k = (i + 1) % pts_.size();
  return wrap_angle(heading_[i] + f * wrap_angle(heading_[k] - heading_[i]));
}

double Path::curvature_at(double s_m) const {
  double f = 0.0;
  const std::size_t i = index_of(s_m, f);
  const std::size_t k = (i + 1) % pts_.size();
  return curvature_[i] + f * (curvature_[k] - curvature_[i]);
}

Eigen::Vector2d Path::normal_at(double s_m) const {
  const double h = heading_at(s_m);
  return {-std::sin(h), std::cos(h)};
}

PathProjection Path::project_segment(const Eigen::Vector2d& p, std::size_t i) const {
  const std::size_t k = (i + 1) % pts_.size();
  const Eigen::Vector2d a = pts_[i];
  const Eigen::Vector2d ab = pts_[k] - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  const Eigen::Vector2d q = a + t * ab;
  const double cross = ab.x() * (p - a).y() - ab.y() * (p - a).x();
  const double dist = (p - q).norm();
  return {wrap((static_cast<double>(i) + t) * ds_m_), cross >= 0 ? dist : -dist};
}

PathProjection Path::project(const Eigen::Vector2d& p) const {
  const std::size_t segs = closed_ ? pts_.size() : pts_.size() - 1;
  PathProjection best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < segs; ++i) {
    const PathProjection pr = project_segment(p, i);
    if (std::abs(pr.lateral_m) < best_d) {
      best_d = std::abs(pr.lateral_m);
      best = pr;
    }
  }
  return best;
}

PathProjection Path::project(const Eigen::Vector2d& p, double s_hint_m, double window_m) const {
  const auto n = static_cast<std::ptrdiff_t>(pts_.size());
  const auto centre = static_cast<std::ptrdiff_t>(wrap(s_hint_m) / ds_m_);
  const auto half = static_cast<std::ptrdiff_t>(std::ceil(window_m / ds_m_));
  if (2 * half + 1 >= n) return project(p);
  PathProjection best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::ptrdiff_t d = -half; d <= half; ++d) {
    std::ptrdiff_t i = centre + d;
    if (closed_) {
      i = (i % n + n) % n;
    } else if (i < 0 || i >= n - 1) {
      continue;
    }
    const PathProjection pr = project_segment(p, static_cast<std::size_t>(i));
    if (std::abs(pr.lateral_m) < best_d) {
      best_d = std::abs(pr.lateral_m);
      best = pr;
    }
  }
  return best;
}

double Path::forward_distance(double s_from_m, double s_to_m) const {
  double d = s_to_m - s_from_m;
  if (!closed_) return d;
  d = std::fmod(d, length_m_);
  if (d <= -length_m_ / 2) d += length_m_;
  if (d > length_m_ / 2) d -= length_m_;
  return d;
}

}  // namespace sp::sim
