#include "supervisor/stop_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace sp::sup {
namespace {

TEST(SupStopDistance, RequiredDistanceFormula) {
  const StopDistanceParams p;  // t 0.5 s, a 4 m/s^2, margin 1.5 m
  EXPECT_DOUBLE_EQ(required_stop_distance_m(0.0, p), 1.5);
  EXPECT_DOUBLE_EQ(required_stop_distance_m(10.0, p), 10.0 * 0.5 + 100.0 / 8.0 + 1.5);
  EXPECT_DOUBLE_EQ(required_stop_distance_m(-3.0, p), 1.5) << "no reverse";
}

TEST(SupStopDistance, MaxSpeedIsTheInverseOfRequiredDistance) {
  const StopDistanceParams p;
  for (double v : {0.5, 2.0, 5.0, 11.1, 16.0}) {
    EXPECT_NEAR(max_speed_to_stop_within_mps(required_stop_distance_m(v, p), p), v, 1e-9);
  }
  EXPECT_EQ(max_speed_to_stop_within_mps(1.0, p), 0.0) << "inside the margin";
  EXPECT_EQ(max_speed_to_stop_within_mps(std::nan(""), p), 0.0);
  EXPECT_EQ(max_speed_to_stop_within_mps(std::numeric_limits<double>::infinity(), p),
            std::numeric_limits<double>::infinity());
}

TEST(SupStopDistance, TheCapPlansAGentlerStopThatStaysOutsideTheEmergencyCurve) {
  const StopDistanceParams p;  // cap: 1.5 s, 2.5 m/s^2; emergency: 0.5 s, 4.0 m/s^2; margin 1.5 m
  // 18 m: 1.5 v + v^2 / 5 = 16.5  ->  v = 2.5 (sqrt(2.25 + 4 * 16.5 / 5) - 1.5) = 2.5 (sqrt(15.45) - 1.5).
  EXPECT_NEAR(stop_cap_speed_mps(18.0, p), 2.5 * (std::sqrt(15.45) - 1.5), 1e-12);
  EXPECT_NEAR(check_stop_distance(0.0, 18.0, p).speed_cap_mps, stop_cap_speed_mps(18.0, p), 1e-12);
  for (double d : {2.0, 5.0, 10.0, 20.0, 40.0}) {
    const double cap = stop_cap_speed_mps(d, p);
    EXPECT_LT(cap, max_speed_to_stop_within_mps(d, p)) << d;
    EXPECT_FALSE(check_stop_distance(cap, d, p).inside) << "at the cap the car is outside required(v), d = " << d;
    // A car 0.3 s late on the cap (the actuator lag) is still outside.
    EXPECT_FALSE(check_stop_distance(stop_cap_speed_mps(d - 0.3 * cap, p), d - 0.3 * cap, p).inside);
  }
  EXPECT_EQ(stop_cap_speed_mps(1.0, p), 0.0) << "inside the margin";
  StopDistanceParams bad = p;
  bad.cap_decel_mps2 = 5.0;  // harder than the emergency assumption
  EXPECT_NE(bad.validate(), "");
  bad = p;
  bad.cap_react_s = 0.1;  // quicker than the emergency assumption
  EXPECT_NE(bad.validate(), "");
}

// The barrier bound: at the cap it is the rate the cap falls at under the moving car, so a car
// riding the cap and braking at the bound stays on it; above the cap it brakes harder, under it
// less; a car at rest with room ahead may accelerate.
TEST(SupStopDistance, TheCapsBarrierBoundIsTheRateTheCapFallsAtAndBrakesHarderAboveIt) {
  const StopDistanceParams p;  // cap 1.5 s, 2.5 m/s^2, margin 1.5 m, recovery 1 1/s
  for (double d : {1.8, 3.0, 10.0, 30.0}) {
    const double v = stop_cap_speed_mps(d, p);
    const double dt = 1e-6;
    const double cap_rate = (stop_cap_speed_mps(d - v * dt, p) - v) / dt;  // d(cap)/dt at speed v
    EXPECT_NEAR(stop_cap_accel_bound_mps2(v, d, p), cap_rate, 1e-4) << d;
    EXPECT_LT(stop_cap_accel_bound_mps2(v + 0.2, d, p), stop_cap_accel_bound_mps2(v, d, p)) << d;
    EXPECT_GT(stop_cap_accel_bound_mps2(0.5 * v, d, p), stop_cap_accel_bound_mps2(v, d, p)) << d;
    // Above the cap, h = d - cap_stop_distance(v) < 0 returns at the recovery rate:
    // h' = -v - (cap_react + v / cap_decel) a = -rate * h at a = the bound.
    const double v_over = v + 0.3;
    const double h = d - cap_stop_distance_m(v_over, p);
    const double a = stop_cap_accel_bound_mps2(v_over, d, p);
    EXPECT_NEAR(-v_over - (p.cap_react_s + v_over / p.cap_decel_mps2) * a, -p.cap_recovery_rate_1ps * h, 1e-9);
  }
  EXPECT_GT(stop_cap_accel_bound_mps2(0.0, 10.0, p), 0.0) << "at rest with room to move";
  EXPECT_EQ(stop_cap_accel_bound_mps2(5.0, std::numeric_limits<double>::infinity(), p),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(stop_cap_accel_bound_mps2(5.0, std::nan(""), p), stop_cap_accel_bound_mps2(5.0, 0.0, p))
      << "unknown distance is an obstacle at 0 m";
  StopDistanceParams bad = p;
  bad.cap_recovery_rate_1ps = 0.0;
  EXPECT_NE(bad.validate().find("cap_recovery_rate_1ps"), std::string::npos);
}

TEST(SupStopDistance, InsideMeansTheCarCanNoLongerStopInTime) {
  const StopDistanceParams p;
  const double v = 10.0;
  const double req = required_stop_distance_m(v, p);
  EXPECT_FALSE(check_stop_distance(v, req + 0.01, p).inside);
  EXPECT_TRUE(check_stop_distance(v, req - 0.01, p).inside);
  EXPECT_FALSE(check_stop_distance(v, std::numeric_limits<double>::infinity(), p).inside);
  const StopDistanceCheck unknown = check_stop_distance(v, std::nan(""), p);
  EXPECT_TRUE(unknown.inside) << "unknown distance is an obstacle at 0 m";
  EXPECT_EQ(unknown.distance_m, 0.0);
  EXPECT_EQ(unknown.speed_cap_mps, 0.0);
  EXPECT_TRUE(check_stop_distance(v, -5.0, p).inside);
}

}  // namespace
}  // namespace sp::sup
