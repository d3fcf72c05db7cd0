// The model card loader (torch-free, sp::model_card) under hostile cards (issue 15): every
// architecture field bounded before a network is built, nesting bounded, tokens clipped, the
// errors FILE:LINE: field: reason.
#include "nets/model_card.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support/hostile_inputs.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {

class ModelCardBounds : public ::testing::Test {
 protected:
  std::string put(const std::string& text) {
    const std::string p = dir_.file("m.json");
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  /// The shipped SpeedNet card, as the base of each hostile variant.
  static nlohmann::json shipped() {
    std::ifstream in("assets/models/speednet.json");
    return nlohmann::json::parse(in);
  }
  std::string refusal(const std::string& path) {
    try {
      (void)read_card(path);
    } catch (const ModelError& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused";
    return {};
  }
  sp::test::TempDir dir_{"sp_card"};
};

TEST_F(ModelCardBounds, EveryShippedCardLoadsAndItsParameterCountIsTheSpecs) {
  for (const char* m : {"speednet", "speednet_lstm", "speednet_vanilla", "speednet_noaug", "speednet_noaug_vanilla",
                        "lateralnet"}) {
    const ModelCard c = read_card(std::string("assets/models/") + m + ".json");
    EXPECT_EQ(c.parameter_count, c.net.parameter_count()) << m;
  }
}

// Reproducer: `out_channels: 1e9` asked LibTorch for 1.15 TB. Refused from the card alone.
TEST_F(ModelCardBounds, OutChannels1e9IsRefusedBeforeAnyNetIsBuilt) {
  nlohmann::json j = shipped();
  j["net"]["convs"][3]["out_channels"] = 1000000000;
  const std::string path = put(j.dump(2));
  const std::string msg = refusal(path);
  EXPECT_NE(msg.find(path + ":"), std::string::npos);
  EXPECT_NE(msg.find(": net.convs[3].out_channels: 1000000000 is out of range [1, 2048]"), std::string::npos) << msg;
  // The line is the one that holds the value.
  const std::string text = j.dump(2);
  const std::size_t at = text.find("1000000000");
  const int want = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_EQ(msg.substr(0, msg.find(": net.")), path + ":" + std::to_string(want));
}

TEST_F(ModelCardBounds, AFloatOutChannelsIsNotTruncated) {
  nlohmann::json j = shipped();
  j["net"]["convs"][0]["out_channels"] = 1e30;  // get<int>() of this was undefined behaviour
  EXPECT_NE(refusal(put(j.dump())).find("net.convs[0].out_channels: 1e+30 is not an integer"), std::string::npos);
}

TEST_F(ModelCardBounds, TheTotalParameterCountIsBoundedFromTheShapes) {
  // Each field in range, the whole too big: 8 FC layers of 65536 (34 G parameters).
  nlohmann::json j = shipped();
  j["arch"] = "lateral";
  j["output"] = "curvature_1pm";
  j["net"]["temporal"] = 0;
  j["net"]["fc"] = std::vector<int>(8, 65536);
  const std::string msg = refusal(put(j.dump(2)));
  EXPECT_NE(msg.find(": net: net spec: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("parameters, more than the 100000000 allowed"), std::string::npos) << msg;
}

TEST_F(ModelCardBounds, ParameterCountMustMatchTheSpec) {
  nlohmann::json j = shipped();
  j["parameter_count"] = 5;
  EXPECT_NE(refusal(put(j.dump(2))).find("parameter_count: 5 differs from the 161783 of the net described"),
            std::string::npos);
}

// Reproducer: a model card nested 100 000 deep crashed `eval` (SIGSEGV).
TEST_F(ModelCardBounds, Nested100000DeepIsRefused) {
  const std::string path = put(test::deeply_nested_json("{\"training\":", 100000, "}"));
  EXPECT_EQ(refusal(path), path + ":1: JSON nested deeper than 64 levels (refused)");
}

// Found by fuzz_model_card: a number that overflows a double (json out_of_range 406) escaped
// the loader as an uncaught nlohmann exception (std::terminate).
TEST_F(ModelCardBounds, ANumberBeyondADoubleIsRefusedWithItsLine) {
  std::string text = shipped().dump(2);
  const std::size_t at = text.find("\"parameter_count\": ") + 19;
  text.replace(at, text.find_first_of(",\n", at) - at, "1e30797195435");
  const std::string path = put(text);
  const int want = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  const std::string msg = refusal(path);
  EXPECT_EQ(msg.substr(0, msg.find(": corrupt JSON")), path + ":" + std::to_string(want)) << msg;
  EXPECT_NE(msg.find("number overflow"), std::string::npos) << msg;
}

TEST_F(ModelCardBounds, HugeTokensAreClipped) {
  nlohmann::json j = shipped();
  j["arch"] = std::string(2u << 20, 'q');  // 2 MB (a bigger card is refused by its size first)
  const std::string msg = refusal(put(j.dump()));
  EXPECT_LT(msg.size(), 500u);
  EXPECT_NE(msg.find("arch: "), std::string::npos) << msg.substr(0, 500);
}

TEST_F(ModelCardBounds, WeightsDigestRoundTripsAndIsValidated) {
  ModelCard c = read_card("assets/models/lateralnet.json");
  const std::string bytes = "abc";
  c.weights_digest = weights_digest_of(bytes.data(), bytes.size());
  // FNV-1a 64 of "abc" with the reference offset basis 14695981039346656037 (the copy this
  // replaced dropped its last digit and gave e16801510db89efd).
  EXPECT_EQ(c.weights_digest, "fnv1a64:e71fa2190541574b");
  write_card(dir_.file("w.json"), c);
  EXPECT_EQ(read_card(dir_.file("w.json")).weights_digest, c.weights_digest);
  nlohmann::json j = to_json(c);
  j["weights_digest"] = "md5:1234";
  EXPECT_NE(refusal(put(j.dump())).find("weights_digest: 'md5:1234' is not fnv1a64"), std::string::npos);
}

TEST_F(ModelCardBounds, TheEgoHeadFlagRoundTripsAndCardsWithoutItHaveNone) {
  ModelCard c = read_card("assets/models/speednet.json");
  EXPECT_FALSE(c.net.ego_head) << "the shipped cards predate the field";
  c.net.ego_head = true;
  c.parameter_count = c.net.parameter_count();
  write_card(dir_.file("e.json"), c);
  const ModelCard back = read_card(dir_.file("e.json"));
  EXPECT_TRUE(back.net.ego_head);
  EXPECT_EQ(back.parameter_count, c.parameter_count);
  nlohmann::json j = to_json(c);
  j["net"]["ego_head"] = 1;
  EXPECT_NE(refusal(put(j.dump())).find("ego_head: expected true or false"), std::string::npos);
  j = to_json(c);
  j["arch"] = "vanilla";
  EXPECT_NE(refusal(put(j.dump())).find("ego_head"), std::string::npos) << "no ego head without an LSTM";
}

TEST_F(ModelCardBounds, TheMotionInputFlagRoundTripsAndCardsWithoutItHaveNone) {
  ModelCard c = read_card("assets/models/speednet.json");
  EXPECT_FALSE(c.net.motion_input) << "the shipped cards predate the field";
  EXPECT_EQ(c.input.motion_std, (std::array<float, 3>{1.0F, 1.0F, 1.0F}));
  c.net.motion_input = true;
  c.input.motion_std = {0.25F, 0.5F, 0.125F};
  c.parameter_count = c.net.parameter_count();
  write_card(dir_.file("m.json"), c);
  const ModelCard back = read_card(dir_.file("m.json"));
  EXPECT_TRUE(back.net.motion_input);
  EXPECT_EQ(back.input.motion_std, c.input.motion_std);
  EXPECT_EQ(back.parameter_count, c.parameter_count);
  nlohmann::json j = to_json(c);
  j["net"]["motion_input"] = "yes";
  EXPECT_NE(refusal(put(j.dump())).find("motion_input: expected true or false"), std::string::npos);
  j = to_json(c);
  j["input"]["motion_std"] = {0.25, 0.0, 0.125};
  EXPECT_NE(refusal(put(j.dump())).find("motion_std > 0"), std::string::npos);
  j["input"]["motion_std"] = {0.25, 0.5};
  EXPECT_NE(refusal(put(j.dump())).find("motion_std: expected 3 values"), std::string::npos);
  j = to_json(read_card("assets/models/lateralnet.json"));
  j["net"]["motion_input"] = true;
  EXPECT_NE(refusal(put(j.dump())).find("motion_input"), std::string::npos) << "LateralNet has no motion input";
}

}  // namespace
}  // namespace sp::nets
