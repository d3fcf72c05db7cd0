#include "nets/train_step.h"

#include <gtest/gtest.h>

#include "nets/tiny_spec.h"

namespace sp::nets {
namespace {

// Synthetic sequences whose speed is written in the image: brightness rises with the label.
std::pair<torch::Tensor, torch::Tensor> synthetic_batch() {
  auto label = torch::linspace(0.1, 0.9, 8).view({2, 4});  // [B=2, T=4], normalized speeds
  auto x = label.view({2, 4, 1, 1, 1}).expand({2, 4, 3, 24, 30}).contiguous() * 2.0 - 1.0;
  return {x, label};
}

std::pair<std::vector<double>, torch::Tensor> run(int steps, Arch arch, double lr) {
  torch::manual_seed(7);
  Net net(testing::tiny_spec(arch));
  torch::optim::Adam opt(net.module()->parameters(), torch::optim::AdamOptions(lr));
  auto [x, y] = synthetic_batch();
  std::vector<double> losses;
  for (int i = 0; i < steps; ++i) {
    LstmState state;  // each step restarts the sequences
    losses.push_back(train_step(net, opt, x, y, state, {/*lambda_p=*/1.0, /*lambda_reg=*/1e-6}).total);
  }
  return {losses, torch::cat({net.module()->parameters()[0].flatten(), net.module()->parameters().back().flatten()})};
}

}  // namespace

TEST(TrainStep, SeededStepsAreDeterministic) {
  torch::set_num_threads(2);
  auto [loss_a, weights_a] = run(3, Arch::kLstmLp, 1e-3);
  auto [loss_b, weights_b] = run(3, Arch::kLstmLp, 1e-3);
  EXPECT_EQ(loss_a, loss_b);
  EXPECT_TRUE(torch::equal(weights_a, weights_b));
}

TEST(TrainStep, CarriesADetachedStateBetweenWindows) {
  torch::manual_seed(7);
  Net net(testing::tiny_spec(Arch::kLstm));
  torch::optim::Adam opt(net.module()->parameters(), torch::optim::AdamOptions(1e-3));
  auto [x, y] = synthetic_batch();
  LstmState state;
  train_step(net, opt, x, y, state, {});
  ASSERT_TRUE(state.defined());
  EXPECT_FALSE(state.h.requires_grad());
  EXPECT_NO_THROW(train_step(net, opt, x, y, state, {}));  // would throw if the graph were kept
}

TEST(TrainStep, OverfitsATinySyntheticDataset) {
  // Stated bound: from ~0.1 the total loss falls below 1e-3 within 300 Adam steps.
  for (Arch arch : {Arch::kVanilla, Arch::kLstmLp}) {
    auto [losses, unused] = run(300, arch, 3e-3);
    EXPECT_LT(losses.back(), 1e-3) << to_string(arch) << " first " << losses.front();
    EXPECT_LT(losses.back(), 0.05 * losses.front()) << to_string(arch);
  }
}

}  // namespace sp::nets
