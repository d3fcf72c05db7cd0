// Net: one built network of either kind behind one interface, so loading, training, streaming
// prediction and VisualBackProp are written once.
//
// Contract: forward(x [B,T,C,H,W], state) -> {output [B,T] (normalized label units), state'};
// LateralNet ignores the state. module() is the registered torch module (parameters, save/load,
// train()/eval()).
#pragma once

#include <torch/torch.h>

#include <utility>

#include "nets/lateral_net.h"
#include "nets/net_spec.h"
#include "nets/speed_net.h"

namespace sp::nets {

class Net {
 public:
  /// Throws std::invalid_argument for a spec that does not validate.
  explicit Net(const NetSpec& spec, float output_bias = 0.5F);

  std::pair<torch::Tensor, LstmState> forward(const torch::Tensor& x, const LstmState& state = {});
  [[nodiscard]] const NetSpec& spec() const { return spec_; }
  std::shared_ptr<torch::nn::Module> module();
  ConvStack& trunk();
  /// The SpeedNet inside (null for LateralNet).
  SpeedNet& speed() { return speed_; }
  [[nodiscard]] int64_t parameter_count();

 private:
  NetSpec spec_;
  SpeedNet speed_{nullptr};
  LateralNet lateral_{nullptr};
};

}  // namespace sp::nets
