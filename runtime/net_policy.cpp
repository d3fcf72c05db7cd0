#include "runtime/net_policy.h"

#include <limits>

#include "nets/predictor.h"

namespace sp::rt {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

NetSpeedPolicy::NetSpeedPolicy(const std::string& model, bool explain)
    : net_(std::make_unique<nets::Predictor>(nets::Predictor::load(model, 1))), explain_(explain) {}

NetSpeedPolicy::~NetSpeedPolicy() = default;

double NetSpeedPolicy::target_speed_mps(const cv::Mat& frame, const PolicyContext& ctx) {
  rest_.update(ctx.vehicle.speed_mps);
  if (!rest_.at_rest()) {
    rest_since_s_ = -1.0;
  } else if (rest_since_s_ < 0.0) {
    rest_since_s_ = ctx.t_s;
  } else if (!net_->card().net.motion_input && ctx.t_s - rest_since_s_ >= kRestResetS) {
    net_->reset();  // at rest, no motion input: answer as at an episode start (net_policy.h)
  }
  try {
    const double v = net_->predict(frame);
    if (explain_) mask_ = net_->explain(frame);
    return v;
  } catch (const std::exception&) {
    return kNaN;
  }
}

void NetSpeedPolicy::reset() {
  net_->reset();
  rest_ = data::StopSegmenter{};
  rest_since_s_ = -1.0;
}

NetLateralPolicy::NetLateralPolicy(const std::string& model)
    : net_(std::make_unique<nets::Predictor>(nets::Predictor::load(model, 1))) {}

NetLateralPolicy::~NetLateralPolicy() = default;

double NetLateralPolicy::curvature_1pm(const cv::Mat& frame, const PolicyContext& /*ctx*/) {
  try {
    return net_->predict(frame);
  } catch (const std::exception&) {
    return kNaN;
  }
}

void NetLateralPolicy::reset() { net_->reset(); }

}  // namespace sp::rt
