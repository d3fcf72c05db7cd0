#include "nets/train_step.h"

namespace sp::nets {

StepResult train_step(Net& net, torch::optim::Optimizer& opt, const torch::Tensor& x, const torch::Tensor& label,
                      LstmState& state, const LossWeights& w, const torch::Tensor& mask) {
  net.module()->train();
  opt.zero_grad();
  auto [pred, next] = net.forward(x, state);
  LossTerms loss = speed_loss(pred, label, *net.module(), w, mask);
  loss.total.backward();
  opt.step();
  state = next.detach();
  return {loss.total.item<double>(), loss.mse.item<double>(), loss.lp.item<double>(), pred.detach()};
}

}  // namespace sp::nets
