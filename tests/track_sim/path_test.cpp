#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "track_sim/path.h"

namespace sp::sim {
namespace {

Path circle(double r) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 720; ++i) {
    const double a = 2 * kPi * i / 720;
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return Path(pts, /*closed=*/true, 0.25);
}

TEST(Path, CircleLengthCurvatureAndWrap) {
  const Path p = circle(8.0);
  EXPECT_NEAR(p.length_m(), 2 * kPi * 8.0, 0.01);
  for (double s = 0; s < p.length_m(); s += 3.3) EXPECT_NEAR(p.curvature_at(s), 1.0 / 8.0, 1e-3);
  EXPECT_NEAR(p.wrap(-1.0), p.length_m() - 1.0, 1e-9);
  EXPECT_NEAR(p.wrap(p.length_m() + 2.0), 2.0, 1e-9);
}

TEST(Path, ProjectionGivesArcLengthAndSignedLateral) {
  const Path p({{0, 0}, {100, 0}}, /*closed=*/false, 0.5);
  const PathProjection a = p.project({30.2, 1.5});
  EXPECT_NEAR(a.s_m, 30.2, 1e-9);
  EXPECT_NEAR(a.lateral_m, 1.5, 1e-9);
  const PathProjection b = p.project({70.0, -2.0}, 68.0, 5.0);
  EXPECT_NEAR(b.s_m, 70.0, 1e-9);
  EXPECT_NEAR(b.lateral_m, -2.0, 1e-9);
}

TEST(Path, ForwardDistanceWrapsOnALoop) {
  const Path p = circle(8.0);
  const double L = p.length_m();
  EXPECT_NEAR(p.forward_distance(L - 1.0, 1.0), 2.0, 1e-9);
  EXPECT_NEAR(p.forward_distance(1.0, L - 1.0), -2.0, 1e-9);
}

TEST(Path, RefusesDegenerateInput) {
  EXPECT_THROW(Path({{0, 0}}, false), std::invalid_argument);
  EXPECT_THROW(Path({{0, 0}, {1, 0}}, false, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace sp::sim
