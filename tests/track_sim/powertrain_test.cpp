#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "track_sim/powertrain.h"

namespace sp::sim {
namespace {

TEST(Powertrain, FirstOrderLagReaches63PercentAtTheTimeConstant) {
  VehicleParams p;
  Powertrain pt(p);
  double a = 0;
  for (int i = 0; i < 30; ++i) a = pt.step(1.0, 0.01);  // 0.3 s
  EXPECT_NEAR(a, 1.0 - std::exp(-1.0), 1e-9);
}

TEST(Powertrain, LimitsAndGuards) {
  VehicleParams p;
  Powertrain pt(p);
  for (int i = 0; i < 1000; ++i) pt.step(50.0, 0.01);
  EXPECT_NEAR(pt.achieved_accel_mps2(), p.max_accel_mps2, 1e-6);
  const double held = pt.achieved_accel_mps2();
  EXPECT_EQ(pt.step(std::numeric_limits<double>::quiet_NaN(), 0.01), held);
  EXPECT_EQ(pt.step(-1.0, 0.0), held);
  EXPECT_EQ(pt.step(-1.0, -0.01), held);
}

TEST(LongitudinalModel, BrakesStopTheCarButNeverReverseIt) {
  LongitudinalModel m(VehicleParams{}, 5.0);
  for (int i = 0; i < 1000; ++i) m.step(-5.0, 0.01);
  EXPECT_EQ(m.speed_mps(), 0.0);
  EXPECT_EQ(m.accel_mps2(), 0.0);
}

TEST(LongitudinalModel, DragLimitsTopSpeed) {
  LongitudinalModel m(VehicleParams{});
  for (int i = 0; i < 60000; ++i) m.step(0.5, 0.01);
  VehicleParams p;
  // Terminal speed where drag + rolling resistance balance 0.5 m/s^2.
  EXPECT_NEAR(m.speed_mps(), std::sqrt((0.5 - p.rolling_resist_mps2) / p.drag_coeff_1pm), 0.05);
}

TEST(VehicleParams, ValidateNamesTheProblem) {
  VehicleParams p;
  EXPECT_EQ(p.validate(), "");
  p.wheelbase_m = 10.0;
  EXPECT_NE(p.validate().find("wheelbase_m"), std::string::npos);
}

}  // namespace
}  // namespace sp::sim
