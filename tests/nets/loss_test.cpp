#include "nets/loss.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sp::nets {

TEST(Loss, TemporalDifferencePenaltyOnHandComputedSequences) {
  // label  0 1 3 6 : differences 1 2 3
  // pred   0 2 2 5 : differences 2 0 3   -> errors -1 2 0 -> squares 1 4 0 -> mean 5/3
  auto label = torch::tensor({0.0F, 1.0F, 3.0F, 6.0F}).view({1, 4});
  auto pred = torch::tensor({0.0F, 2.0F, 2.0F, 5.0F}).view({1, 4});
  EXPECT_NEAR(temporal_difference_penalty(pred, label).item<float>(), 5.0F / 3.0F, 1e-6F);
  // A constant offset does not change the differences: Lp = 0 while MSE is not.
  EXPECT_NEAR(temporal_difference_penalty(label + 7.0F, label).item<float>(), 0.0F, 1e-6F);
  // Batch rows are averaged together: second row differences match exactly.
  auto label2 = torch::stack({label.squeeze(0), label.squeeze(0)});
  auto pred2 = torch::stack({pred.squeeze(0), label.squeeze(0)});
  EXPECT_NEAR(temporal_difference_penalty(pred2, label2).item<float>(), 5.0F / 6.0F, 1e-6F);
  // One frame has no difference.
  EXPECT_EQ(temporal_difference_penalty(pred.narrow(1, 0, 1), label.narrow(1, 0, 1)).item<float>(), 0.0F);
}

TEST(Loss, MaskRestrictsMseAndLpToTheCountedFrames) {
  // label 0 1 3 6, pred 0 2 2 5; mask 0 1 1 1 (first frame is burn-in)
  // MSE over frames 1..3: (1 + 1 + 1) / 3 = 1; Lp over the pairs (1,2), (2,3): errors 2, 0 -> 4/2 = 2
  auto label = torch::tensor({0.0F, 1.0F, 3.0F, 6.0F}).view({1, 4});
  auto pred = torch::tensor({0.0F, 2.0F, 2.0F, 5.0F}).view({1, 4});
  auto mask = torch::tensor({0.0F, 1.0F, 1.0F, 1.0F}).view({1, 4});
  EXPECT_NEAR(temporal_difference_penalty(pred, label, mask).item<float>(), 2.0F, 1e-6F);
  torch::nn::Linear lin(1, 1);
  LossTerms t = speed_loss(pred, label, *lin, {/*lambda_p=*/0.5, /*lambda_reg=*/0.0}, mask);
  EXPECT_NEAR(t.mse.item<float>(), 1.0F, 1e-6F);
  EXPECT_NEAR(t.total.item<float>(), 1.0F + 0.5F * 2.0F, 1e-6F);
  // An all-ones mask equals no mask.
  auto ones = torch::ones({1, 4});
  EXPECT_NEAR(temporal_difference_penalty(pred, label, ones).item<float>(), 5.0F / 3.0F, 1e-6F);
  EXPECT_NEAR(speed_loss(pred, label, *lin, {}, ones).mse.item<float>(), torch::mse_loss(pred, label).item<float>(), 1e-6F);
}

TEST(Loss, WeightDecayCoversWeightsNotBiases) {
  torch::nn::Linear lin(2, 1);
  torch::NoGradGuard no_grad;
  lin->weight.copy_(torch::tensor({{3.0F, 4.0F}}));
  lin->bias.fill_(100.0F);
  EXPECT_NEAR(weight_l2(*lin).item<float>(), 25.0F, 1e-5F);
}

TEST(Loss, TotalIsMsePlusWeightedTerms) {
  torch::nn::Linear lin(2, 1);
  {
    torch::NoGradGuard no_grad;
    lin->weight.copy_(torch::tensor({{1.0F, 2.0F}}));
  }
  auto label = torch::tensor({0.0F, 1.0F, 3.0F, 6.0F}).view({1, 4});
  auto pred = torch::tensor({0.0F, 2.0F, 2.0F, 5.0F}).view({1, 4});
  // MSE = (0 + 1 + 1 + 1) / 4 = 0.75; Lp = 5/3; L2 = 5
  LossTerms t = speed_loss(pred, label, *lin, {/*lambda_p=*/0.3, /*lambda_reg=*/0.01});
  EXPECT_NEAR(t.mse.item<float>(), 0.75F, 1e-6F);
  EXPECT_NEAR(t.total.item<float>(), 0.75F + 0.3F * 5.0F / 3.0F + 0.01F * 5.0F, 1e-5F);
  LossTerms plain = speed_loss(pred, label, *lin, {});
  EXPECT_NEAR(plain.total.item<float>(), 0.75F, 1e-6F);
}

TEST(Loss, TheEgoTermIsTheMseOfTheKnownCountedFramesWeightedIn) {
  torch::nn::Linear lin(2, 1);
  auto label = torch::tensor({1.0F, 1.0F, 1.0F, 1.0F}).view({1, 4});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Ego errors 1, 2, (unknown), 3.
  EgoTarget ego{torch::tensor({2.0F, 2.0F, 5.0F, 0.0F}).view({1, 4}), torch::tensor({1.0F, 0.0F, nan, 3.0F}).view({1, 4})};
  EXPECT_NEAR(ego_speed_error(ego).item<float>(), (1.0F + 4.0F + 9.0F) / 3.0F, 1e-6F) << "NaN labels do not count";
  auto mask = torch::tensor({0.0F, 1.0F, 1.0F, 1.0F}).view({1, 4});
  EXPECT_NEAR(ego_speed_error(ego, mask).item<float>(), (4.0F + 9.0F) / 2.0F, 1e-6F) << "nor burn-in frames";
  LossTerms t = speed_loss(label, label, *lin, {0.0, 0.0, /*lambda_ego=*/0.5}, {}, ego);
  EXPECT_NEAR(t.total.item<float>(), 0.5F * 14.0F / 3.0F, 1e-5F);
  EXPECT_TRUE(std::isfinite(t.total.item<float>()));
  // The gradient reaches the ego output only where the label is known.
  auto pred = ego.pred.clone().requires_grad_(true);
  ego_speed_error({pred, ego.label}).backward();
  EXPECT_EQ(pred.grad()[0][2].item<float>(), 0.0F);
  EXPECT_NE(pred.grad()[0][3].item<float>(), 0.0F);
  LossTerms none = speed_loss(label, label, *lin, {0.0, 0.0, 0.5});
  EXPECT_EQ(none.total.item<float>(), 0.0F) << "no ego head, no ego term";
}

}  // namespace sp::nets
