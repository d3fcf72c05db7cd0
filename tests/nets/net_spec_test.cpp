#include "nets/net_spec.h"

#include <gtest/gtest.h>

namespace sp::nets {

TEST(NetSpec, DefaultSpecsValidateAndFollowThePaperLayout) {
  for (Arch a : {Arch::kVanilla, Arch::kLstm, Arch::kLstmLp, Arch::kLateral}) EXPECT_NO_THROW(default_spec(a).validate());
  const NetSpec s = default_spec(Arch::kLstmLp);
  ASSERT_EQ(s.convs.size(), 7U);
  for (std::size_t i = 1; i < s.convs.size(); ++i) EXPECT_LE(s.convs[i].kernel, s.convs[i - 1].kernel);
  EXPECT_EQ(s.fc.size(), 2U);  // + the output FC = 3 FC layers
  EXPECT_EQ(s.input_h, 240);
  EXPECT_EQ(s.input_w, 300);
}

TEST(NetSpec, ArchNamesRoundTripAndUnknownIsRefused) {
  for (Arch a : {Arch::kVanilla, Arch::kLstm, Arch::kLstmLp, Arch::kLateral}) EXPECT_EQ(arch_from_string(to_string(a)), a);
  EXPECT_THROW(arch_from_string("gru"), std::invalid_argument);
}

TEST(NetSpec, ValidateNamesTheBadField) {
  NetSpec s = default_spec(Arch::kLstm);
  s.convs[2].stride = 0;
  try {
    s.validate();
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("convs[2].stride"), std::string::npos) << e.what();
  }
  s = default_spec(Arch::kLstm);
  s.convs.push_back({8, 9, 1});  // 7 convs leave 2x4: a 9x9 kernel does not fit
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

TEST(NetSpec, TheEgoSpeedHeadIsCountedAndOnlyForTheLstmNets) {
  NetSpec s = default_spec(Arch::kLstmLp);
  const std::int64_t without = s.parameter_count();
  s.ego_head = true;
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.parameter_count(), without + s.temporal + 1) << "one linear output of the LSTM state";
  for (Arch a : {Arch::kVanilla, Arch::kLateral}) {
    NetSpec t = default_spec(a);
    t.ego_head = true;
    try {
      t.validate();
      ADD_FAILURE() << to_string(a) << ": an ego head must be refused";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("ego_head"), std::string::npos) << e.what();
    }
  }
}

TEST(NetSpec, AMotionInputDoublesTheFirstConvsInputChannelsAndIsOnlyForSpeedNet) {
  for (Arch a : {Arch::kVanilla, Arch::kLstm, Arch::kLstmLp}) {
    NetSpec s = default_spec(a);
    const std::int64_t without = s.parameter_count();
    s.motion_input = true;
    EXPECT_NO_THROW(s.validate());
    EXPECT_EQ(s.input_channels(), 6);
    const ConvSpec& c0 = s.convs.front();
    EXPECT_EQ(s.parameter_count(), without + 3 * c0.out_channels * c0.kernel * c0.kernel)
        << "three more input channels of the first conv, nothing else";
  }
  NetSpec lateral = default_spec(Arch::kLateral);
  lateral.motion_input = true;
  try {
    lateral.validate();
    ADD_FAILURE() << "a motion input on LateralNet must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("motion_input"), std::string::npos) << e.what();
  }
}

}  // namespace sp::nets
