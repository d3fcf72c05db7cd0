// The ORACLE policies: the privileged expert driver (track_sim/expert_driver.h) standing in for
// the networks, to test the closed loop (supervisor, controllers, tree, logs) without any
// trained model. They live on the simulator's side of the vehicle port and read the ground
// truth of the session they are bound to, which a network never sees; figures obtained with
// them measure the loop, not the learned policies.
//
// Contract: target_speed_mps() returns the expert's wanted speed, curvature_1pm() its pure-
// pursuit curvature, both computed at the camera rate from the session's current state.
#pragma once

#include <optional>

#include "runtime/policy.h"
#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

namespace sp::rt {

class OracleSpeedPolicy final : public SpeedPolicy {
 public:
  /// The session outlives the policy.
  OracleSpeedPolicy(const sim::SimSession& session, const sim::DriverStyle& style);
  double target_speed_mps(const cv::Mat& frame, const PolicyContext& ctx) override;
  void reset() override;
  [[nodiscard]] const char* name() const override { return "oracle"; }

 private:
  const sim::SimSession& session_;
  sim::DriverStyle style_;
  std::optional<sim::ExpertDriver> expert_;  ///< optional: re-made by reset()
};

class OracleLateralPolicy final : public LateralPolicy {
 public:
  OracleLateralPolicy(const sim::SimSession& session, const sim::DriverStyle& style);
  double curvature_1pm(const cv::Mat& frame, const PolicyContext& ctx) override;
  void reset() override;
  [[nodiscard]] const char* name() const override { return "oracle"; }

 private:
  const sim::SimSession& session_;
  sim::DriverStyle style_;
  std::optional<sim::ExpertDriver> expert_;  ///< optional: re-made by reset()
};

}  // namespace sp::rt
