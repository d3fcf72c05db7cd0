// MODEL.pt + MODEL.json as a pair (issue 15, "nothing lost"): the card carries the digest of its
// weights, a mismatched pair is refused, and a save killed between its two renames is rolled
// forward so a reader never uses new weights with an old card. Also: NetSpec's torch-free
// parameter count equals the built network's, and hostile specs never reach LibTorch.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nets/model_io.h"
#include "nets/tiny_spec.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {
namespace fs = std::filesystem;

class ModelPair : public ::testing::Test {
 protected:
  std::string save(const std::string& name, Arch arch, int seed, const std::string& tag) {
    torch::manual_seed(seed);
    Net net(testing::tiny_spec(arch));
    ModelCard card;
    card.input.crop_w = 30;
    card.input.crop_h = 24;
    card.input.frame_w = 32;
    card.input.frame_h = 24;
    card.output = is_speed(arch) ? "label_speed_mps" : "curvature_1pm";
    card.data_ids = {tag};
    const std::string model = dir_.file(name);
    save_model(model, net, card);
    return model;
  }
  sp::test::TempDir dir_{"sp_model_pair"};
};

TEST_F(ModelPair, SaveRecordsTheWeightsDigestAndLeavesNoTempFiles) {
  const std::string m = save("a", Arch::kLstm, 1, "first");
  const ModelCard card = read_card(m + ".json");
  std::ifstream in(m + ".pt", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(card.weights_digest, weights_digest_of(bytes.data(), bytes.size()));
  EXPECT_FALSE(fs::exists(m + ".pt.tmp"));
  EXPECT_FALSE(fs::exists(m + ".json.tmp"));
  EXPECT_EQ(load_model(m).card.data_ids, std::vector<std::string>{"first"});
}

// Reproducer: the pair was renamed one after the other, so a kill between them left new weights
// beside the old card. The staged card (MODEL.json.tmp) is complete before MODEL.pt changes.
TEST_F(ModelPair, AKillBetweenTheRenamesIsRolledForwardToTheNewPair) {
  const std::string m = save("m", Arch::kLstm, 1, "old");
  const std::string next = save("next", Arch::kLstm, 2, "new");
  // The state after step 3 of save_model(m, ...): new weights, old card, new card staged.
  fs::copy_file(next + ".pt", m + ".pt", fs::copy_options::overwrite_existing);
  fs::copy_file(next + ".json", m + ".json.tmp");
  const LoadedModel l = load_model(m);
  EXPECT_EQ(l.card.data_ids, std::vector<std::string>{"new"});
  EXPECT_EQ(l.card.weights_digest, read_card(next + ".json").weights_digest);
}

TEST_F(ModelPair, WeightsReplacedWithoutTheirCardAreRefused) {
  const std::string m = save("m", Arch::kLstm, 1, "old");
  const std::string other = save("other", Arch::kLstm, 2, "other");
  fs::copy_file(other + ".pt", m + ".pt", fs::copy_options::overwrite_existing);  // same shapes
  try {
    (void)load_model(m);
    FAIL() << "a mismatched pair was loaded";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("m.json: weights_digest fnv1a64:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("card/weights mismatch"), std::string::npos) << msg;
  }
  // A half-written staged card is no roll-forward target either.
  std::ofstream(m + ".json.tmp") << "{\"format\": \"speedpilot-mo";
  EXPECT_THROW((void)load_model(m), ModelError);
}

TEST_F(ModelPair, CardsWithoutADigestStillLoad) {
  // The shipped ablation model (trained before 21 Dec 2026) predates the digest.
  LoadedModel l = load_model("assets/models/speednet_noaug");
  EXPECT_TRUE(l.card.weights_digest.empty());
  EXPECT_EQ(l.card.parameter_count, l.net.parameter_count());
}

TEST(NetSpecCount, TheTorchFreeParameterCountIsTheBuiltNetworks) {
  for (Arch a : {Arch::kVanilla, Arch::kLstm, Arch::kLstmLp, Arch::kLateral}) {
    for (const NetSpec& s : {default_spec(a), testing::tiny_spec(a)}) {
      Net net(s);
      EXPECT_EQ(s.parameter_count(), net.parameter_count()) << to_string(a);
    }
  }
}

TEST(NetSpecCount, HostileSpecsAreRefusedBeforeLibTorchAllocates) {
  NetSpec s = default_spec(Arch::kLstmLp);
  s.convs[3].out_channels = 1000000000;  // the 1.15 TB card
  EXPECT_THROW(Net{s}, std::invalid_argument);
  s = default_spec(Arch::kLstmLp);
  s.fc = {65536, 65536};  // every field in range, 4.3 G parameters in all
  try {
    Net net(s);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameters, more than the 100000000 allowed"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sp::nets
