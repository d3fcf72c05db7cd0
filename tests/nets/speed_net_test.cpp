#include "nets/speed_net.h"

#include <gtest/gtest.h>

#include "nets/tiny_spec.h"

namespace sp::nets {

TEST(SpeedNet, DefaultShapesGiveOneSpeedPerFrame) {
  torch::manual_seed(0);
  for (Arch a : {Arch::kVanilla, Arch::kLstmLp}) {
    SpeedNet net(default_spec(a));
    net->eval();
    torch::NoGradGuard no_grad;
    auto [y, state] = net->forward(torch::randn({2, 3, 3, 240, 300}));
    EXPECT_EQ(y.sizes(), (std::vector<int64_t>{2, 3}));
    EXPECT_TRUE((y >= 0).all().item<bool>());  // output ReLU: speeds are non-negative
    EXPECT_EQ(state.defined(), a != Arch::kVanilla);
    if (state.defined()) {
      EXPECT_EQ(state.h.sizes(), (std::vector<int64_t>{1, 2, 32}));
    }
  }
  // The trunk ends in a small map: 2 x 4 x 48.
  SpeedNet net(default_spec(Arch::kLstm));
  EXPECT_EQ(net->trunk()->out_h(), 2);
  EXPECT_EQ(net->trunk()->out_w(), 4);
}

TEST(SpeedNet, StreamingWithCarriedStateEqualsBatchSequence) {
  torch::manual_seed(1);
  SpeedNet net(testing::tiny_spec(Arch::kLstm), /*output_bias=*/5.0F);  // keep the ReLU linear
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 12, 3, 24, 30});
  auto [batch, unused] = net->forward(x);
  LstmState state;
  for (int64_t t = 0; t < x.size(1); ++t) {
    auto [y, next] = net->forward(x.narrow(1, t, 1), state);
    state = next;
    EXPECT_LT((y.squeeze(1) - batch.select(1, t)).abs().max().item<float>(), 1e-5F) << "frame " << t;
  }
}

TEST(SpeedNet, ResetStateChangesTheAnswerOnlyForTheLstm) {
  torch::manual_seed(2);
  auto x = torch::randn({1, 6, 3, 24, 30});
  for (Arch a : {Arch::kVanilla, Arch::kLstm}) {
    SpeedNet net(testing::tiny_spec(a), 5.0F);
    net->eval();
    torch::NoGradGuard no_grad;
    auto [whole, s] = net->forward(x);
    auto [last_fresh, s2] = net->forward(x.narrow(1, 5, 1));  // episode restarted at the last frame
    const float diff = (whole.select(1, 5) - last_fresh.squeeze(1)).abs().max().item<float>();
    if (a == Arch::kVanilla) {
      EXPECT_LT(diff, 1e-6F);  // no temporal state: each frame stands alone
    } else {
      EXPECT_GT(diff, 1e-6F);  // the LSTM remembers the frames before
    }
  }
}

TEST(SpeedNet, TheEgoHeadAddsAnOutputAndLeavesTheSpeedPathAsItIs) {
  NetSpec spec = testing::tiny_spec(Arch::kLstm);
  spec.ego_head = true;
  torch::manual_seed(3);
  SpeedNet net(spec, 5.0F);
  net->eval();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({2, 5, 3, 24, 30});
  const SpeedOut o = net->forward_out(x);
  auto [speed, state] = net->forward(x);
  ASSERT_TRUE(o.ego.defined());
  EXPECT_EQ(o.ego.sizes(), (std::vector<int64_t>{2, 5}));
  EXPECT_TRUE(torch::equal(o.speed, speed));
  EXPECT_TRUE(torch::equal(o.state.h, state.h));
  // The ego head reads the same LSTM state: streaming gives the batch answer frame by frame.
  LstmState s;
  for (int64_t t = 0; t < x.size(1); ++t) {
    const SpeedOut step = net->forward_out(x.narrow(1, t, 1), s);
    s = step.state;
    EXPECT_LT((step.ego.squeeze(1) - o.ego.select(1, t)).abs().max().item<float>(), 1e-5F) << "frame " << t;
  }
  // Its parameters train with the head's, and the built net has as many as the spec counts.
  std::int64_t n = 0;
  for (const auto& p : net->parameters()) n += p.numel();
  EXPECT_EQ(n, spec.parameter_count());
  EXPECT_EQ(net->head_parameters().size(), 4u + 2u + 2u) << "LSTM (4), out (2), ego (2)";
  SpeedNet plain(testing::tiny_spec(Arch::kLstm), 5.0F);
  EXPECT_FALSE(plain->forward_out(x).ego.defined());
}

}  // namespace sp::nets
