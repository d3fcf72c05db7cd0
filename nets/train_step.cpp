#include "nets/train_step.h"

namespace sp::nets {

StepResult train_step(Net& net, torch::optim::Optimizer& opt, const torch::Tensor& x, const torch::Tensor& label,
                      LstmState& state, const LossWeights& w, const torch::Tensor& mask,
                      const std::function<bool(StepResult&)>& before_update) {
  net.module()->train();
  opt.zero_grad();
  auto [pred, next] = net.forward(x, state);
  LossTerms loss = speed_loss(pred, label, *net.module(), w, mask);
  loss.total.backward();
  StepResult r{loss.total.item<double>(), loss.mse.item<double>(), loss.lp.item<double>(), pred.detach()};
  if (!before_update || before_update(r)) opt.step();
  state = next.detach();
  return r;
}

}  // namespace sp::nets
