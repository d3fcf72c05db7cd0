#include "supervisor/speed_caps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::sup {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The limits with a round lateral-acceleration bound (3 m/s^2, not the default), so the
/// expected caps below read as numbers: 3 / 0.125 = 24.
SpeedLimits limits_3g() {
  SpeedLimits l;
  l.a_lat_max_mps2 = 3.0;
  return l;
}

TEST(SupSpeedCaps, CurvatureCapIsSqrtOfLateralAccelOverCurvature) {
  const SpeedLimits l = limits_3g();
  // Hairpin of the default track: 16 m diameter -> kappa = 1/8.
  EXPECT_NEAR(curvature_speed_cap_mps(0.125, l), std::sqrt(3.0 / 0.125), 1e-12);
  EXPECT_NEAR(curvature_speed_cap_mps(-0.125, l), std::sqrt(3.0 / 0.125), 1e-12) << "sign-free";
  EXPECT_EQ(curvature_speed_cap_mps(0.0, l), kInf) << "straight: no curvature cap";
  EXPECT_EQ(curvature_speed_cap_mps(std::nan(""), l), 0.0) << "unknown curvature: deny";
  EXPECT_EQ(curvature_speed_cap_mps(kInf, l), 0.0);
}

TEST(SupSpeedCaps, CurvatureAheadCapsBySpeedThatStillBrakesToTheCurveSpeed) {
  const SpeedLimits l = limits_3g();  // a = 2.0 m/s^2, response 1 s, margin 2 m
  // Hairpin 23 m ahead: v + (v^2 - 24) / 4 = 21  ->  v = -2 + sqrt(4 + 24 + 84) = -2 + sqrt(112).
  const double v23 = -2.0 + std::sqrt(112.0);
  EXPECT_NEAR(curvature_preview_cap_mps(0.125, 23.0, l), v23, 1e-12);
  EXPECT_NEAR(v23 * 1.0 + (v23 * v23 - 24.0) / 4.0, 21.0, 1e-9) << "the cap uses all the room";
  // Inside the margin the curve speed holds; at 0 it is the plain curvature cap.
  EXPECT_NEAR(curvature_preview_cap_mps(0.125, 2.0, l), std::sqrt(24.0), 1e-12);
  EXPECT_NEAR(curvature_preview_cap_mps(0.125, 0.0, l), curvature_speed_cap_mps(0.125, l), 1e-12);
  EXPECT_NEAR(curvature_preview_cap_mps(0.125, -4.0, l), std::sqrt(24.0), 1e-12) << "behind counts as here";
  EXPECT_NEAR(curvature_preview_cap_mps(0.125, std::nan(""), l), std::sqrt(24.0), 1e-12) << "unknown: here";
  EXPECT_EQ(curvature_preview_cap_mps(0.0, 10.0, l), kInf) << "a straight ahead caps nothing";
  // The preview picks the binding curve: a mild curve here binds before a hairpin 40 m on ...
  auto mild_then_hairpin = [](double d) { return d < 5.0 ? 0.05 : (d >= 40.0 ? 0.125 : 0.0); };
  CurvaturePreview p = binding_curvature_ahead(mild_then_hairpin, 50.0, 0.5, l);
  EXPECT_EQ(p.curvature_1pm, 0.05);  // sqrt(60) ~ 7.75 < -2 + sqrt(4 + 24 + 4 * 38) ~ 11.4
  EXPECT_EQ(p.distance_m, 0.0);
  // ... and a hairpin 10 m ahead binds over the mild curve at the car.
  auto mild_then_near_hairpin = [](double d) { return d < 5.0 ? 0.05 : (d >= 10.0 ? 0.125 : 0.0); };
  p = binding_curvature_ahead(mild_then_near_hairpin, 50.0, 0.5, l);
  EXPECT_EQ(p.curvature_1pm, 0.125);  // -2 + sqrt(4 + 24 + 4 * 8) ~ 5.75 < sqrt(60) ~ 7.75 (mild)
  EXPECT_NEAR(p.distance_m, 10.0, 1e-12);
  // A straight: no binding curve.
  p = binding_curvature_ahead([](double) { return 0.0; }, 50.0, 0.5, l);
  EXPECT_EQ(p.curvature_1pm, 0.0);
  // Both feed combine_speed_caps.
  EXPECT_NEAR(combine_speed_caps(l, kInf, 0.125, 23.0, kInf).effective_mps, std::min(l.global_cap_mps, v23), 1e-12);
}

TEST(SupSpeedCaps, ZoneCapResolvesBadValuesToZero) {
  EXPECT_EQ(zone_speed_cap_mps(5.0), 5.0);
  EXPECT_EQ(zone_speed_cap_mps(kInf), kInf);
  EXPECT_EQ(zone_speed_cap_mps(-1.0), 0.0);
  EXPECT_EQ(zone_speed_cap_mps(std::nan("")), 0.0);
}

TEST(SupSpeedCaps, EffectiveCapIsTheMinimumAndNamesItsSource) {
  const SpeedLimits l = limits_3g();
  struct Case {
    double zone, curvature, stop, expected;
    CapSource source;
  };
  const Case cases[] = {
      {kInf, 0.0, kInf, l.global_cap_mps, CapSource::kGlobal},
      {5.0, 0.0, kInf, 5.0, CapSource::kZone},
      {kInf, 0.125, kInf, std::sqrt(24.0), CapSource::kCurvature},
      {kInf, 0.0, 2.0, 2.0, CapSource::kStopDistance},
      {3.0, 0.125, 4.0, 3.0, CapSource::kZone},
      {std::nan(""), 0.0, kInf, 0.0, CapSource::kZone},
      {kInf, 0.0, std::nan(""), 0.0, CapSource::kStopDistance},
  };
  for (const Case& c : cases) {
    const SpeedCaps caps = combine_speed_caps(l, c.zone, c.curvature, /*distance=*/0.0, c.stop);
    EXPECT_NEAR(caps.effective_mps, c.expected, 1e-12);
    EXPECT_EQ(caps.binding, c.source) << cap_source_name(c.source);
    EXPECT_TRUE(std::isfinite(caps.effective_mps));
  }
}

TEST(SupSpeedCaps, OverCapUsesTolerance) {
  const SpeedLimits l;
  EXPECT_FALSE(over_cap(10.0, 10.0, l));
  EXPECT_FALSE(over_cap(10.0 + 0.5 * l.cap_tolerance_mps, 10.0, l));
  EXPECT_TRUE(over_cap(10.0 + 2.0 * l.cap_tolerance_mps, 10.0, l));
}

TEST(SupSpeedCaps, SourceNames) {
  EXPECT_EQ(cap_source_name(CapSource::kGlobal), "global");
  EXPECT_EQ(cap_source_name(CapSource::kZone), "zone");
  EXPECT_EQ(cap_source_name(CapSource::kCurvature), "curvature");
  EXPECT_EQ(cap_source_name(CapSource::kStopDistance), "stop_distance");
  EXPECT_EQ(cap_source_name(static_cast<CapSource>(42)), "unknown");
}

}  // namespace
}  // namespace sp::sup
