// Test doubles of the runtime's edges: a vehicle that reports what the test says (a steady
// speed, fresh bus, a noisy 20 Hz camera) and records what it is asked to do, and policies
// that answer a set value.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "runtime/policy.h"
#include "runtime/vehicle_port.h"

namespace sp::test {

class FakeVehicle final : public rt::VehiclePort {
 public:
  double dt_s = 0.01;
  double speed_mps = 5.0;
  int camera_period_ticks = 5;
  sup::OperatorInput op;  ///< what the operator does this tick (the test edits it)

  rt::VehicleSample sense() override {
    rt::VehicleSample s;
    s.t_s = static_cast<double>(ticks_) * dt_s;
    s.dt_s = dt_s;
    s.vehicle.speed_mps = speed_mps;
    s.second_speed_mps = speed_mps;
    s.op = op;
    if (ticks_ % static_cast<std::uint64_t>(camera_period_ticks) == 0) {
      rt::CameraFrame f;
      f.sequence = ++frames_;
      f.stamp_s = s.t_s;
      f.image = cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(static_cast<double>(frames_ % 200)));
      s.frame = std::move(f);
    }
    return s;
  }
  void actuate(const rt::Actuation& a) override {
    last = a;
    events.insert(events.end(), a.events.begin(), a.events.end());
    ++ticks_;
  }

  rt::Actuation last;
  std::vector<sup::Event> events;

 private:
  std::uint64_t ticks_ = 0;
  std::uint64_t frames_ = 0;
};

class FixedSpeedPolicy final : public rt::SpeedPolicy {
 public:
  explicit FixedSpeedPolicy(double v, double* live = nullptr) : v_(v), live_(live) {}
  double target_speed_mps(const cv::Mat&, const rt::PolicyContext&) override { return live_ ? *live_ : v_; }
  void reset() override {}
  [[nodiscard]] const char* name() const override { return "fixed"; }

 private:
  double v_;
  double* live_;
};

class FixedCurvaturePolicy final : public rt::LateralPolicy {
 public:
  explicit FixedCurvaturePolicy(double k, double* live = nullptr) : k_(k), live_(live) {}
  double curvature_1pm(const cv::Mat&, const rt::PolicyContext&) override { return live_ ? *live_ : k_; }
  void reset() override {}
  [[nodiscard]] const char* name() const override { return "fixed"; }

 private:
  double k_;
  double* live_;
};

}  // namespace sp::test
