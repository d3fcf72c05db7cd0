#include "app/stack/oracle_policy.h"

#include <limits>

namespace sp::app {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

OracleSpeedPolicy::OracleSpeedPolicy(const sim::Track& track, const sim::DriverStyle& style)
    : track_(track), style_(style) {
  reset();
}

double OracleSpeedPolicy::target_speed_mps(const cv::Mat& /*frame*/, const PolicyContext& ctx) {
  if (!ctx.truth) return kNaN;
  expert_->drive(*ctx.truth, ctx.dt_s);
  return expert_->target_speed_mps();
}

void OracleSpeedPolicy::reset() { expert_.emplace(track_, style_); }

OracleLateralPolicy::OracleLateralPolicy(const sim::Track& track, const sim::DriverStyle& style)
    : track_(track), style_(style) {
  reset();
}

double OracleLateralPolicy::curvature_1pm(const cv::Mat& /*frame*/, const PolicyContext& ctx) {
  if (!ctx.truth) return kNaN;
  return expert_->drive(*ctx.truth, ctx.dt_s).curvature_1pm;
}

void OracleLateralPolicy::reset() { expert_.emplace(track_, style_); }

}  // namespace sp::app
