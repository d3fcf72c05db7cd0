#include "nets/net_factory.h"

namespace sp::nets {

Net::Net(const NetSpec& spec, float output_bias) : spec_(spec) {
  spec_.validate();
  if (is_speed(spec_.arch))
    speed_ = SpeedNet(spec_, output_bias);
  else
    lateral_ = LateralNet(spec_);
}

std::pair<torch::Tensor, LstmState> Net::forward(const torch::Tensor& x, const LstmState& state) {
  if (speed_) return speed_->forward(x, state);
  return {lateral_->forward(x), {}};
}

std::shared_ptr<torch::nn::Module> Net::module() {
  if (speed_) return speed_.ptr();
  return lateral_.ptr();
}

ConvStack& Net::trunk() { return speed_ ? speed_->trunk() : lateral_->trunk(); }

int64_t Net::parameter_count() {
  int64_t n = 0;
  for (const auto& p : module()->parameters()) n += p.numel();
  return n;
}

}  // namespace sp::nets
