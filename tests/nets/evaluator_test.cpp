#include "nets/evaluator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "nets/model_io.h"
#include "nets/synthetic_dataset.h"
#include "nets/tiny_spec.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {

namespace fs = std::filesystem;

class Evaluator : public ::testing::Test {
 protected:
  void SetUp() override {
    torch::manual_seed(5);
    NetSpec spec = testing::tiny_spec(Arch::kVanilla);
    spec.input_w = 300;  // the default input: the synthetic frames are camera frames (320 x 240)
    spec.input_h = 240;
    Net net(spec);
    ModelCard card;
    card.output = "label_speed_mps";
    card.data_ids = {"synthetic"};
    model_ = dir_.file("m");
    save_model(model_, net, card);
    testing::write_synthetic_speed_dataset(dir_.file("a"), 2, 20, "set-a");
    testing::write_synthetic_speed_dataset(dir_.file("b"), 3, 20, "set-b");
  }

  std::vector<ModelEval> run(const EvalOptions& opt) {
    std::ostringstream progress;
    return evaluate({model_}, {dir_.file("a"), dir_.file("b")}, opt, progress);
  }

  sp::test::TempDir dir_{"sp_evaluator"};
  std::string model_;
};

std::size_t frames(const ModelEval& e, const std::string& id, const std::string& situation) {
  const auto& sits = e.by_dataset.at(id);
  const auto it = sits.find(situation);
  return it == sits.end() ? 0 : it->second.frames;
}

TEST_F(Evaluator, EachDatasetTakesTurnsAndChicanesFromItsOwnTrack) {
  EvalOptions opt;
  EvalTrack curved, straight;
  curved.curvature_1pm = [](double) { return 0.1; };
  curved.chicane_s_m = {{-1.0, 1.0}};  // the synthetic frames all sit at s = 0
  straight.curvature_1pm = [](double) { return 0.0; };
  opt.tracks = {curved, straight};
  const auto e = run(opt).at(0);
  EXPECT_EQ(frames(e, "set-a", "all"), 40u);
  EXPECT_EQ(frames(e, "set-a", "turn"), 40u);
  EXPECT_EQ(frames(e, "set-a", "chicane"), 40u);
  EXPECT_EQ(frames(e, "set-b", "all"), 60u);
  EXPECT_EQ(frames(e, "set-b", "turn"), 0u);
  EXPECT_EQ(frames(e, "set-b", "chicane"), 0u);
  EXPECT_EQ(e.overall.at("turn").frames, 40u);

  opt.tracks = {curved};  // one track: every dataset's
  const auto one = run(opt).at(0);
  EXPECT_EQ(frames(one, "set-b", "turn"), 60u);
  EXPECT_EQ(one.overall.at("chicane").frames, 100u);
}

TEST_F(Evaluator, TheFramesCsvHoldsEveryScoredFrameAndReproducesTheMae) {
  EvalOptions opt;
  EvalTrack curved;
  curved.curvature_1pm = [](double) { return 0.1; };
  opt.tracks = {curved};
  opt.frames_csv = dir_.file("frames.csv");
  const auto e = run(opt).at(0);
  std::ifstream f(opt.frames_csv);
  std::string line;
  ASSERT_TRUE(std::getline(f, line));
  EXPECT_EQ(line.rfind("model,dataset,sequence,frame,t_s,s_m,speed_kph,label,pred,", 0), 0u) << line;
  std::map<std::string, std::size_t> rows;
  double abs_sum = 0.0;
  std::size_t n = 0, turns = 0;
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) c.push_back(x);
    if (line.back() == ',') c.emplace_back();  // an empty last field (no ego-speed head)
    ASSERT_EQ(c.size(), 15u) << line;
    EXPECT_TRUE(c[14].empty()) << "no ego-speed head, no estimate: " << line;
    ++rows[c[1]];
    abs_sum += std::abs(std::stod(c[8]) - std::stod(c[7]));
    ++n;
    turns += c[13].find("turn") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(rows["set-a"], 40u);
  EXPECT_EQ(rows["set-b"], 60u);
  EXPECT_EQ(turns, 100u);
  EXPECT_NEAR(abs_sum / static_cast<double>(n), e.overall.at("all").mae, 1e-3);  // kph, 5 decimals written
  EXPECT_GT(e.overall.at("all").mae, 0.0);
}

TEST_F(Evaluator, ATrackCountThatIsNeitherOneNorOnePerDatasetIsRefused) {
  EvalOptions opt;
  opt.tracks.resize(3);
  try {
    run(opt);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("3 tracks for 2 datasets"), std::string::npos) << e.what();
  }
}

TEST_F(Evaluator, TwoModelsOfOneArchAreToldApartInTable1) {
  std::ostringstream progress;
  fs::copy_file(model_ + ".pt", dir_.file("m2.pt"));
  fs::copy_file(model_ + ".json", dir_.file("m2.json"));
  const auto evals = evaluate({model_, dir_.file("m2")}, {dir_.file("a")}, EvalOptions{}, progress);
  const std::string md = write_table(evals, dir_.file("table1"));
  EXPECT_NE(md.find("| vanilla m | all | 40 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| vanilla m2 | all | 40 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(dir_.path() / "table1.png"));
  // Two files of one name in two folders: the folder tells them apart.
  fs::create_directories(dir_.path() / "r1");
  fs::copy_file(model_ + ".pt", (dir_.path() / "r1" / "m.pt").string());
  fs::copy_file(model_ + ".json", (dir_.path() / "r1" / "m.json").string());
  const auto rounds = evaluate({model_, (dir_.path() / "r1" / "m").string()}, {dir_.file("a")}, EvalOptions{}, progress);
  EXPECT_EQ(model_label(rounds, 1), "vanilla r1/m");
  EXPECT_EQ(model_label(rounds, 0), "vanilla " + dir_.path().filename().string() + "/m");
}

// The ego-speed head is scored against the speed now: a head that always answers 2 m/s (weight 0,
// bias 2 / label scale) scores mean |2 - v| over the frames; a net without one has no figure.
TEST_F(Evaluator, AnEgoSpeedHeadIsScoredAgainstTheSpeedNow) {
  NetSpec spec = testing::tiny_spec(Arch::kLstm);
  spec.input_w = 300;
  spec.input_h = 240;
  spec.ego_head = true;
  Net net(spec);
  ModelCard card;
  card.output = "label_speed_mps";
  card.label_scale = 4.0;
  {
    torch::NoGradGuard no_grad;
    auto p = net.module()->named_parameters();
    p.find("ego.weight")->zero_();
    p.find("ego.bias")->fill_(0.5F);  // x 4 = 2 m/s
  }
  const std::string with_head = dir_.file("ego");
  save_model(with_head, net, card);
  std::ostringstream progress;
  EvalOptions opt;
  opt.frames_csv = dir_.file("ego.csv");
  std::size_t traced = 0;
  opt.on_sequence = [&](const SequenceTrace& q) {
    ASSERT_EQ(q.speed.size(), q.label.size());
    EXPECT_EQ(q.ego.size(), q.model == 1 ? q.label.size() : 0u);
    for (double e : q.ego) EXPECT_NEAR(e, 2.0, 1e-5);
    ++traced;
  };
  const auto evals = evaluate({model_, with_head}, {dir_.file("a"), dir_.file("b")}, opt, progress);
  EXPECT_EQ(traced, 2u * 5u) << "each model, each sequence";
  std::ifstream f(opt.frames_csv);
  std::string line;
  std::getline(f, line);
  EXPECT_NE(line.find(",ego_kph"), std::string::npos) << line;
  std::size_t with_estimate = 0;
  while (std::getline(f, line))
    if (line.rfind(evals.at(1).model + ",", 0) == 0) {
      EXPECT_NEAR(std::stod(line.substr(line.rfind(',') + 1)), 7.2, 1e-3) << line;
      ++with_estimate;
    }
  EXPECT_EQ(with_estimate, 100u);
  EXPECT_LT(evals.at(0).overall.at("all").ego_mae_kph, 0.0) << "no ego head, no figure";
  double sum = 0.0;
  int n = 0;
  for (int seqs : {2, 3}) {  // set-a, set-b
    for (int sq = 0; sq < seqs; ++sq)
      for (int k = 0; k < 20; ++k, ++n) sum += std::abs(2.0 - (1.0 + 0.15 * k + 0.3 * sq)) * 3.6;
  }
  EXPECT_NEAR(evals.at(1).overall.at("all").ego_mae_kph, sum / n, 1e-3);
  EXPECT_EQ(evals.at(1).overall.at("all").frames, 100u);
}

}  // namespace
}  // namespace sp::nets
