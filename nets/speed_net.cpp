#include "nets/speed_net.h"

#include <stdexcept>

namespace sp::nets {

LstmState LstmState::detach() const {
  if (!defined()) return {};
  return {h.detach(), c.detach()};
}

SpeedNetImpl::SpeedNetImpl(NetSpec spec, float output_bias) : spec_(std::move(spec)) {
  spec_.validate();
  if (!is_speed(spec_.arch)) throw std::invalid_argument("SpeedNet: arch must be vanilla, lstm or lstm_lp");
  trunk_ = register_module("trunk", ConvStack(/*in_channels=*/3, spec_.convs, spec_.input_h, spec_.input_w));
  fc1_ = register_module("fc1", torch::nn::Linear(trunk_->flat_size(), spec_.fc[0]));
  fc2_ = register_module("fc2", torch::nn::Linear(spec_.fc[0], spec_.fc[1]));
  if (is_recurrent(spec_.arch)) {
    lstm_ = register_module(
        "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(spec_.fc[1], /*hidden_size=*/spec_.temporal).batch_first(true)));
  } else {
    fc_temporal_ = register_module("fc_temporal", torch::nn::Linear(spec_.fc[1], spec_.temporal));
  }
  out_ = register_module("out", torch::nn::Linear(spec_.temporal, 1));
  torch::NoGradGuard no_grad;
  out_->bias.fill_(output_bias);
}

std::pair<torch::Tensor, LstmState> SpeedNetImpl::forward(const torch::Tensor& x, const LstmState& state) {
  TORCH_CHECK(x.dim() == 5, "SpeedNet expects [B,T,C,H,W], got ", x.sizes());
  const int64_t b = x.size(0), t = x.size(1);
  torch::Tensor f = trunk_->forward(x.flatten(0, 1)).flatten(1);  // [B*T, flat]
  f = torch::relu(fc1_->forward(f));
  f = torch::relu(fc2_->forward(f));
  LstmState next;
  if (is_recurrent(spec_.arch)) {
    auto seq = f.view({b, t, -1});
    std::tuple<torch::Tensor, std::tuple<torch::Tensor, torch::Tensor>> r;
    if (state.defined())
      r = lstm_->forward(seq, std::make_tuple(state.h, state.c));
    else
      r = lstm_->forward(seq);
    f = std::get<0>(r).reshape({b * t, -1});
    next = {std::get<0>(std::get<1>(r)), std::get<1>(std::get<1>(r))};
  } else {
    f = torch::relu(fc_temporal_->forward(f));
  }
  auto y = torch::relu(out_->forward(f)).view({b, t});
  return {y, next};
}

}  // namespace sp::nets
