#include "nets/visual_backprop.h"

#include <gtest/gtest.h>

#include "nets/speed_net.h"

namespace sp::nets {
namespace {

// A single-channel trunk whose kernels are all ones and biases zero: each conv sums a window.
ConvStack ones_trunk(std::vector<ConvSpec> specs, int h, int w) {
  ConvStack trunk(/*in_channels=*/1, std::move(specs), h, w);
  torch::NoGradGuard no_grad;
  for (auto& p : trunk->named_parameters()) {
    if (p.key().find("weight") != std::string::npos)
      p.value().fill_(1.0F);
    else
      p.value().zero_();
  }
  return trunk;
}

}  // namespace

TEST(VisualBackProp, HandBuiltTwoLayerNetGivesTheHandComputedMask) {
  // conv1: 2x2 stride 2 -> [[10, 0], [0, 4]];  conv2: 2x2 stride 1 -> [[14]]
  // back: 14 -> 2x2 of 14 (ones, stride 1) -> * conv1 map = [[140, 0], [0, 56]]
  //       -> 4x4 blocks (ones, stride 2) -> normalized: top-left 1, bottom-right 0.4, rest 0.
  auto trunk = ones_trunk({{1, /*kernel=*/2, /*stride=*/2}, {1, 2, 1}}, 4, 4);
  auto x = torch::tensor({1.0F, 2.0F, 0.0F, 0.0F, 3.0F, 4.0F, 0.0F, 0.0F, 0.0F, 0.0F, 1.0F, 1.0F, 0.0F, 0.0F, 1.0F, 1.0F}).view({1, 1, 4, 4});
  auto mask = visual_backprop(trunk, x);
  auto expected = torch::tensor({1.0F, 1.0F, 0.0F, 0.0F, 1.0F, 1.0F, 0.0F, 0.0F, 0.0F, 0.0F, 0.4F, 0.4F, 0.0F, 0.0F, 0.4F, 0.4F}).view({4, 4});
  EXPECT_LT((mask - expected).abs().max().item<float>(), 1e-6F) << mask;
}

TEST(VisualBackProp, OutputPaddingRestoresOddSizes) {
  // 5x5 input, 2x2 stride 2 -> 2x2 map: (2-1)*2 + 2 = 4, so output_padding 1 gives back 5x5;
  // the last row and column are never covered by a window and stay 0.
  auto trunk = ones_trunk({{1, 2, 2}}, 5, 5);
  auto x = torch::zeros({1, 1, 5, 5});
  x[0][0][0][0] = 1.0F;  // only the top-left window responds
  auto mask = visual_backprop(trunk, x);
  ASSERT_EQ(mask.sizes(), (std::vector<int64_t>{5, 5}));
  EXPECT_FLOAT_EQ(mask[0][0].item<float>(), 1.0F);
  EXPECT_FLOAT_EQ(mask[1][1].item<float>(), 1.0F);
  EXPECT_FLOAT_EQ(mask[2][2].item<float>(), 0.0F);
  EXPECT_FLOAT_EQ(mask.select(0, 4).abs().sum().item<float>(), 0.0F);
}

TEST(VisualBackProp, AveragesChannelsAfterTheRelu) {
  // Two channels: +ones and -ones. After ReLU the second is 0, so the channel mean is half the
  // first and the normalized mask equals the single-channel one.
  ConvStack trunk(1, std::vector<ConvSpec>{{2, 2, 2}}, 4, 4);
  {
    torch::NoGradGuard no_grad;
    auto w = trunk->named_parameters()["conv0.weight"];  // shares the parameter's storage
    w[0].fill_(1.0F);
    w[1].fill_(-1.0F);
    trunk->named_parameters()["conv0.bias"].zero_();
  }
  auto x = torch::tensor({1.0F, 1.0F, 0.0F, 0.0F, 1.0F, 1.0F, 0.0F, 0.0F, 0.0F, 0.0F, 2.0F, 2.0F, 0.0F, 0.0F, 2.0F, 2.0F}).view({1, 1, 4, 4});
  auto mask = visual_backprop(trunk, x);
  EXPECT_FLOAT_EQ(mask[3][3].item<float>(), 1.0F);
  EXPECT_FLOAT_EQ(mask[0][0].item<float>(), 0.5F);
  EXPECT_FLOAT_EQ(mask[0][3].item<float>(), 0.0F);
}

TEST(VisualBackProp, SpeedNetTrunkGivesAnInputSizedMaskInUnitRange) {
  torch::manual_seed(0);
  SpeedNet net(default_spec(Arch::kLstmLp));
  auto mask = visual_backprop(net->trunk(), torch::rand({1, 3, 240, 300}));
  ASSERT_EQ(mask.sizes(), (std::vector<int64_t>{240, 300}));
  EXPECT_GE(mask.min().item<float>(), 0.0F);
  EXPECT_LE(mask.max().item<float>(), 1.0F);
}

TEST(VisualBackProp, RefusesMapsThatDoNotMatchTheLayers) {
  std::vector<torch::Tensor> maps{torch::ones({1, 1, 3, 3})};
  EXPECT_THROW(visual_backprop(maps, {{1, 2, 2}}, 20, 20), std::invalid_argument);
  EXPECT_THROW(visual_backprop(maps, {}, 4, 4), std::invalid_argument);
}

}  // namespace sp::nets
