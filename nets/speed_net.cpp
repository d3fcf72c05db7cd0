#include "nets/speed_net.h"

#include <stdexcept>

#include "nets/init.h"

namespace sp::nets {

LstmState LstmState::detach() const {
  if (!defined()) return {};
  return {h.detach(), c.detach()};
}

SpeedNetImpl::SpeedNetImpl(NetSpec spec, float output_bias) : spec_(std::move(spec)) {
  spec_.validate();
  if (!is_speed(spec_.arch)) throw std::invalid_argument("SpeedNet: arch must be vanilla, lstm or lstm_lp");
  trunk_ = register_module("trunk", ConvStack(spec_.input_channels(), spec_.convs, spec_.input_h, spec_.input_w));
  fc1_ = register_module("fc1", torch::nn::Linear(trunk_->flat_size(), spec_.fc[0]));
  fc2_ = register_module("fc2", torch::nn::Linear(spec_.fc[0], spec_.fc[1]));
  if (is_recurrent(spec_.arch)) {
    lstm_ = register_module(
        "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(spec_.fc[1], /*hidden_size=*/spec_.temporal).batch_first(true)));
  } else {
    fc_temporal_ = register_module("fc_temporal", torch::nn::Linear(spec_.fc[1], spec_.temporal));
  }
  out_ = register_module("out", torch::nn::Linear(spec_.temporal, 1));
  if (spec_.ego_head) ego_ = register_module("ego", torch::nn::Linear(spec_.temporal, 1));
  relu_init(*trunk_);
  relu_init(*fc1_);
  relu_init(*fc2_);
  if (fc_temporal_) relu_init(*fc_temporal_);
  head_init(out_, /*weight_std=*/0.01, output_bias);
  if (ego_) head_init(ego_, /*weight_std=*/0.01, output_bias);
}

std::pair<torch::Tensor, LstmState> SpeedNetImpl::forward(const torch::Tensor& x, const LstmState& state) {
  SpeedOut o = forward_out(x, state);
  return {o.speed, o.state};
}

SpeedOut SpeedNetImpl::forward_out(const torch::Tensor& x, const LstmState& state) {
  TORCH_CHECK(x.dim() == 5, "SpeedNet expects [B,T,C,H,W], got ", x.sizes());
  const int64_t b = x.size(0), t = x.size(1);
  return head_out(features(x.flatten(0, 1)).view({b, t, -1}), state);
}

torch::Tensor SpeedNetImpl::features(const torch::Tensor& x) {
  TORCH_CHECK(x.dim() == 4, "SpeedNet::features expects [N,C,H,W], got ", x.sizes());
  torch::Tensor f = trunk_->forward(x).flatten(1);
  f = torch::relu(fc1_->forward(f));
  return torch::relu(fc2_->forward(f));
}

std::pair<torch::Tensor, LstmState> SpeedNetImpl::head(const torch::Tensor& f, const LstmState& state) {
  SpeedOut o = head_out(f, state);
  return {o.speed, o.state};
}

SpeedOut SpeedNetImpl::head_out(const torch::Tensor& f_in, const LstmState& state) {
  TORCH_CHECK(f_in.dim() == 3, "SpeedNet::head expects [B,T,F], got ", f_in.sizes());
  const int64_t b = f_in.size(0), t = f_in.size(1);
  torch::Tensor f;
  LstmState next;
  if (is_recurrent(spec_.arch)) {
    std::tuple<torch::Tensor, std::tuple<torch::Tensor, torch::Tensor>> r;
    if (state.defined())
      r = lstm_->forward(f_in, std::make_tuple(state.h, state.c));
    else
      r = lstm_->forward(f_in);
    f = std::get<0>(r).reshape({b * t, -1});
    next = {std::get<0>(std::get<1>(r)), std::get<1>(std::get<1>(r))};
  } else {
    f = torch::relu(fc_temporal_->forward(f_in.reshape({b * t, -1})));
  }
  // Training sees the linear output so a sample predicted below zero still has a gradient (a
  // dead output ReLU froze earlier runs at the mean speed); inference clamps, which can only
  // lower the error since every label is >= 0.
  auto y = out_->forward(f).view({b, t});
  if (!is_training()) y = torch::relu(y);
  return {y, ego_ ? ego_->forward(f).view({b, t}) : torch::Tensor(), next};
}

std::vector<torch::Tensor> SpeedNetImpl::frame_parameters() {
  std::vector<torch::Tensor> p = trunk_->parameters();
  for (auto* m : {fc1_.get(), fc2_.get()})
    for (auto& t : m->parameters()) p.push_back(t);
  return p;
}

std::vector<torch::Tensor> SpeedNetImpl::head_parameters() {
  std::vector<torch::Tensor> p = is_recurrent(spec_.arch) ? lstm_->parameters() : fc_temporal_->parameters();
  for (auto& t : out_->parameters()) p.push_back(t);
  if (ego_)
    for (auto& t : ego_->parameters()) p.push_back(t);
  return p;
}

}  // namespace sp::nets
