// The two-phase trainer end to end on a small synthetic dataset whose frame brightness encodes
// the speed label: files written, the frame phase is seeded-deterministic, the recurrent net takes
// over the vanilla net's per-frame part exactly and its head phase lowers the validation error.
#include "nets/trainer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "nets/dataset/dataset_writer.h"
#include "nets/model_io.h"

namespace sp::nets {
namespace {
namespace fs = std::filesystem;

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sp_trainer_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    data_ = (root_ / "data").string();
    data::DatasetMeta meta;
    meta.id = "synthetic-speed";
    meta.track = "none";
    data::DatasetWriter w(data_, meta);
    // Six drive sequences of 48 frames: a speed ramp, the frame grey level follows the label.
    for (int s = 0; s < 6; ++s) {
      data::SequenceInfo info;
      info.kind = "drive";
      info.lap = s + 1;
      w.begin_sequence(info);
      for (int k = 0; k < 48; ++k) {
        const double v = 1.0 + 0.15 * k + 0.3 * s;  // 1 .. 9.6 m/s
        cv::Mat img(240, 320, CV_8UC3, cv::Scalar::all(20.0 + 24.0 * v));
        cv::circle(img, {160 + 6 * s, 120}, 20, cv::Scalar(0, 0, 255), cv::FILLED);
        data::FrameLabel l;
        l.frame = k;
        l.t_s = 0.05 * k;
        l.speed_mps = v;
        l.label_speed_mps = v;
        l.target_speed_mps = v;
        l.lap = s + 1;
        w.add_frame(img, l);
      }
      w.end_sequence(false, "");
    }
  }
  void TearDown() override { fs::remove_all(root_); }

  TrainConfig config(const std::string& arch, const std::string& out) const {
    TrainConfig c;
    c.data_dirs = {data_};
    c.arch = arch;
    c.out = (root_ / out).string();
    c.epochs = 2;
    c.frame_batch = 8;
    c.max_steps_per_epoch = 12;
    c.threads = 1;
    c.val_fraction = 0.2;
    c.head_steps = 40;
    c.head_rounds = 2;
    c.window = 8;
    c.burn_in = 8;
    c.batch = 4;
    c.lr = 3e-3;
    return c;
  }

  fs::path root_;
  std::string data_;
};

TEST_F(TrainerTest, FramePhaseWritesTheModelAndIsDeterministic) {
  std::ostringstream sink;
  const TrainReport a = train(config("vanilla", "a"), sink);
  const TrainReport b = train(config("vanilla", "b"), sink);
  ASSERT_EQ(a.epochs.size(), 2u);
  for (const char* ext : {".pt", ".json", ".last.pt", ".log.csv", ".train.png"})
    EXPECT_TRUE(fs::exists(root_ / (std::string("a") + ext))) << ext;
  for (std::size_t e = 0; e < a.epochs.size(); ++e) {
    EXPECT_EQ(a.epochs[e].phase, "frames");
    EXPECT_EQ(a.epochs[e].train_loss, b.epochs[e].train_loss) << "epoch " << e;
    EXPECT_EQ(a.epochs[e].val_mae, b.epochs[e].val_mae) << "epoch " << e;
  }
  const LoadedModel m = load_model((root_ / "a").string());
  EXPECT_EQ(m.card.net.arch, Arch::kVanilla);
  EXPECT_EQ(m.card.training.at("phases"), "frames");
  EXPECT_TRUE(std::isfinite(m.card.metrics.at("val_speed_mae_kph").get<double>()));
}

TEST_F(TrainerTest, RecurrentNetTakesOverTheVanillaFramePartAndTrainsItsHead) {
  std::ostringstream sink;
  train(config("vanilla", "v"), sink);
  TrainConfig c = config("lstm_lp", "r");
  c.init_from = (root_ / "v").string();
  const TrainReport r = train(c, sink);
  ASSERT_EQ(r.epochs.size(), 2u);
  EXPECT_EQ(r.epochs.front().phase, "head");
  EXPECT_GT(r.epochs.front().train_lp, 0.0);  // lambda_p > 0 for lstm_lp and the term is logged
  // Measured here: train MSE 0.0122 -> 0.0010, validation MAE 1.53 -> 0.38 kph over the 2 rounds.
  EXPECT_LT(r.epochs.back().train_mse, 0.5 * r.epochs.front().train_mse) << "the head learns";
  EXPECT_LT(r.epochs.back().val_mae, r.epochs.front().val_mae) << "and generalizes to the held-out sequence";

  LoadedModel v = load_model((root_ / "v").string());
  LoadedModel l = load_model((root_ / "r").string());
  EXPECT_EQ(l.card.net.arch, Arch::kLstmLp);
  EXPECT_EQ(l.card.label_scale, v.card.label_scale);
  EXPECT_EQ(l.card.input.mean, v.card.input.mean);
  auto lp = l.net.module()->named_parameters();
  int compared = 0;
  for (const auto& p : v.net.module()->named_parameters()) {
    if (p.key().rfind("trunk.", 0) != 0 && p.key().rfind("fc1.", 0) != 0 && p.key().rfind("fc2.", 0) != 0) continue;
    ASSERT_NE(lp.find(p.key()), nullptr) << p.key();
    EXPECT_TRUE(torch::equal(*lp.find(p.key()), p.value())) << p.key() << " changed in the head phase";
    ++compared;
  }
  EXPECT_EQ(compared, 2 * 7 + 2 * 2);  // 7 convs + fc1 + fc2, weight and bias each
}

TEST_F(TrainerTest, InitFromMustBeAVanillaModel) {
  std::ostringstream sink;
  TrainConfig c = config("vanilla", "v");
  c.init_from = (root_ / "missing").string();
  EXPECT_THROW(train(c, sink), std::invalid_argument);  // only lstm / lstm_lp take --init-from
}

}  // namespace
}  // namespace sp::nets
