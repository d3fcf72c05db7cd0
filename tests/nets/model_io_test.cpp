#include "nets/model_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nets/tiny_spec.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {

namespace fs = std::filesystem;

class ModelIo : public ::testing::Test {
 protected:
  std::string save(const std::string& name, Arch arch) {
    torch::manual_seed(4);
    Net net(testing::tiny_spec(arch));
    ModelCard card;
    card.input.crop_w = 30;
    card.input.crop_h = 24;
    card.input.frame_w = 32;
    card.input.frame_h = 24;
    card.output = is_speed(arch) ? "label_speed_mps" : "curvature_1pm";
    card.data_ids = {"synthetic"};
    const std::string model = dir_.file(name);
    save_model(model, net, card);
    return model;
  }

  static void expect_error(const std::string& model, const std::string& file, const std::string& words) {
    try {
      load_model(model);
      FAIL() << "expected ModelError";
    } catch (const ModelError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file), std::string::npos) << msg;
      EXPECT_NE(msg.find(words), std::string::npos) << msg;
    }
  }

  sp::test::TempDir dir_{"sp_model_io"};
};

TEST_F(ModelIo, RoundTripGivesTheSameOutputsAndCard) {
  const std::string model = save("speed", Arch::kLstmLp);
  torch::manual_seed(4);
  Net original(testing::tiny_spec(Arch::kLstmLp));
  LoadedModel loaded = load_model(model + ".pt");  // any of MODEL, MODEL.pt, MODEL.json
  EXPECT_EQ(loaded.card.net.arch, Arch::kLstmLp);
  EXPECT_EQ(loaded.card.data_ids, std::vector<std::string>{"synthetic"});
  EXPECT_EQ(loaded.card.parameter_count, original.parameter_count());
  torch::NoGradGuard no_grad;
  original.module()->eval();
  auto x = torch::randn({1, 3, 3, 24, 30});
  auto a = original.forward(x).first, b = loaded.net.forward(x).first;
  EXPECT_TRUE(torch::equal(a, b));
}

TEST_F(ModelIo, MissingFilesAreNamed) {
  expect_error(dir_.file("nothing"), "nothing.json", "missing");
  const std::string model = save("speed", Arch::kLstm);
  fs::remove(model + ".pt");
  expect_error(model, "speed.pt", "missing");
}

TEST_F(ModelIo, CorruptCardGivesFileAndLine) {
  const std::string model = save("speed", Arch::kLstm);
  std::ofstream(model + ".json") << "{\n  \"format\": \"speedpilot-model\",\n  \"version\": 1,,\n}\n";
  expect_error(model, "speed.json:3", "corrupt");
}

TEST_F(ModelIo, CorruptWeightsAreRefused) {
  // A card written by save_model carries the digest of its weights: corrupt weights no longer
  // match it, and the message names both files.
  const std::string model = save("speed", Arch::kLstm);
  std::ofstream(model + ".pt", std::ios::trunc) << "not a zip archive";
  expect_error(model, "speed.pt", "does not match");
}

TEST_F(ModelIo, CardWeightsArchMismatchIsRefused) {
  // A vanilla card next to LSTM weights: the loader finds tensors the arch does not have.
  const std::string lstm = save("speed", Arch::kLstm);
  const std::string vanilla = save("other", Arch::kVanilla);
  fs::copy_file(lstm + ".pt", vanilla + ".pt", fs::copy_options::overwrite_existing);
  expect_error(vanilla, "other.pt", "mismatch");
}

TEST_F(ModelIo, CardWeightsShapeMismatchIsRefused) {
  const std::string model = save("speed", Arch::kLstm);
  ModelCard card = read_card(model + ".json");
  card.net.fc = {12, 8};  // weights have fc1 16 wide
  card.parameter_count = card.net.parameter_count();  // consistent card: the weights must catch it
  write_card(model + ".json", card);
  expect_error(model, "speed.pt", "shape");
}

TEST_F(ModelIo, CardThatDoesNotDescribeAModelIsRefused) {
  const std::string model = save("lat", Arch::kLateral);
  ModelCard card = read_card(model + ".json");
  card.output = "label_speed_mps";
  nlohmann::json j = to_json(card);
  std::ofstream(model + ".json") << j.dump();
  expect_error(model, "lat.json", "output");
}

}  // namespace
}  // namespace sp::nets
