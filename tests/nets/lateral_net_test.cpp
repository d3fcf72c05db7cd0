#include "nets/lateral_net.h"

#include <gtest/gtest.h>

#include "nets/tiny_spec.h"

namespace sp::nets {

TEST(LateralNet, OneSignedCurvaturePerFrame) {
  torch::manual_seed(0);
  LateralNet net(default_spec(Arch::kLateral));
  net->eval();
  torch::NoGradGuard no_grad;
  EXPECT_EQ(net->forward(torch::randn({4, 3, 240, 300})).sizes(), (std::vector<int64_t>{4}));
  auto seq = net->forward(torch::randn({2, 3, 3, 240, 300}));
  EXPECT_EQ(seq.sizes(), (std::vector<int64_t>{2, 3}));
}

TEST(LateralNet, SequenceForwardEqualsPerFrame) {
  torch::manual_seed(3);
  LateralNet net(testing::tiny_spec(Arch::kLateral));
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 4, 3, 24, 30});
  auto seq = net->forward(x);
  for (int64_t t = 0; t < 4; ++t)
    EXPECT_LT((net->forward(x.select(1, t)) - seq.select(1, t)).abs().max().item<float>(), 1e-6F);
}

TEST(LateralNet, RefusesASpeedSpec) { EXPECT_THROW(LateralNet(default_spec(Arch::kLstm)), std::invalid_argument); }

}  // namespace sp::nets
