#include "runtime/sim/oracle_policy.h"

namespace sp::rt {

OracleSpeedPolicy::OracleSpeedPolicy(const sim::SimSession& session, const sim::DriverStyle& style)
    : session_(session), style_(style) {
  reset();
}

double OracleSpeedPolicy::target_speed_mps(const cv::Mat& /*frame*/, const PolicyContext& ctx) {
  expert_->drive(session_.ground_truth(), ctx.dt_s);
  return expert_->target_speed_mps();
}

void OracleSpeedPolicy::reset() { expert_.emplace(session_.track(), style_); }

OracleLateralPolicy::OracleLateralPolicy(const sim::SimSession& session, const sim::DriverStyle& style)
    : session_(session), style_(style) {
  reset();
}

double OracleLateralPolicy::curvature_1pm(const cv::Mat& /*frame*/, const PolicyContext& ctx) {
  return expert_->drive(session_.ground_truth(), ctx.dt_s).curvature_1pm;
}

void OracleLateralPolicy::reset() { expert_.emplace(session_.track(), style_); }

}  // namespace sp::rt
