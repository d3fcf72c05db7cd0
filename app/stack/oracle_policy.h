// The ORACLE policies: the privileged expert driver (track_sim/expert_driver.h) standing in for
// the networks, to test the closed-loop stack (supervisor, controllers, tree, logs) without any
// trained model. They read PolicyContext::truth (the simulator's ground truth), which a network
// never sees; figures obtained with them measure the stack, not the learned policies.
//
// Contract: target_speed_mps() returns the expert's wanted speed, curvature_1pm() its pure-
// pursuit curvature, both computed at the camera rate. A context without ground truth yields
// NaN (the supervisor then faults), never an exception.
#pragma once

#include <optional>

#include "app/stack/policy.h"
#include "track_sim/expert_driver.h"

namespace sp::app {

class OracleSpeedPolicy final : public SpeedPolicy {
 public:
  OracleSpeedPolicy(const sim::Track& track, const sim::DriverStyle& style);
  double target_speed_mps(const cv::Mat& frame, const PolicyContext& ctx) override;
  void reset() override;
  [[nodiscard]] const char* name() const override { return "oracle"; }

 private:
  const sim::Track& track_;
  sim::DriverStyle style_;
  std::optional<sim::ExpertDriver> expert_;  ///< optional: re-made by reset()
};

class OracleLateralPolicy final : public LateralPolicy {
 public:
  OracleLateralPolicy(const sim::Track& track, const sim::DriverStyle& style);
  double curvature_1pm(const cv::Mat& frame, const PolicyContext& ctx) override;
  void reset() override;
  [[nodiscard]] const char* name() const override { return "oracle"; }

 private:
  const sim::Track& track_;
  sim::DriverStyle style_;
  std::optional<sim::ExpertDriver> expert_;  ///< optional: re-made by reset()
};

}  // namespace sp::app
