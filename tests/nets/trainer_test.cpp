// The trainer's phases on a small synthetic dataset whose frame brightness encodes the speed
// label: files written, the frame phase is seeded-deterministic, the recurrent net takes over the
// vanilla net's per-frame part exactly and its head phase lowers the validation error, the
// end-to-end phase lowers the loss and moves the trunk, validation on --val-data is what eval
// scores; the ego-speed head and the motion input train and are kept when going on (a widened
// first conv starts as its source, a label only motion explains is learned); the shared helpers
// (flipped samples, burn-in windows, the frames a motion input differences) on hand-built cases.
// The data plan itself (styles, validation datasets) is training_set_test.cpp.
#include "nets/trainer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <random>

#include "nets/dataset/augment_flip.h"
#include "nets/dataset/dataset_writer.h"
#include "nets/evaluator.h"
#include "nets/frame_cache.h"
#include "nets/model_io.h"
#include "nets/predictor.h"
#include "nets/preprocess.h"
#include "nets/sequence_predict.h"
#include "nets/tiny_spec.h"
#include "nets/train_run.h"
#include "nets/training_set.h"
#include "nets/window_sampler.h"
#include "nets/synthetic_dataset.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {
namespace fs = std::filesystem;

class TrainerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = root_.file("data");
    // Six drive sequences of 48 frames: a speed ramp, the frame grey level follows the label.
    testing::write_synthetic_speed_dataset(data_, 6, 48);
  }

  TrainConfig config(const std::string& arch, const std::string& out) const {
    TrainConfig c;
    c.data_dirs = {data_};
    c.arch = arch;
    c.out = root_.file(out);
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

  /// An end-to-end run writing `out` from the head model "h", itself on the vanilla model "v"
  /// (both trained here first, deliberately short: 2 x 4 frame steps, 10 head steps, so that
  /// there is loss left).
  TrainConfig e2e_config(const std::string& out, std::ostream& sink) const {
    TrainConfig v = config("vanilla", "v");
    v.max_steps_per_epoch = 4;
    train(v, sink);
    TrainConfig h = config("lstm_lp", "h");
    h.init_from = root_.file("v");
    h.head_steps = 10;
    h.head_rounds = 1;
    train(h, sink);
    TrainConfig c = config("lstm_lp", out);
    c.e2e_from = root_.file("h");
    c.e2e_steps = 24;
    c.e2e_rounds = 2;
    c.e2e_lr = 1e-3;
    c.e2e_window = 4;
    c.e2e_burn_in = 6;
    c.e2e_batch = 3;
    c.e2e_accum = 2;
    return c;
  }

  /// Going on end to end from `model` with `cfg` (which lacks a part `model` has) is refused,
  /// naming the model and the part.
  void expect_dropping_refused(TrainConfig cfg, const std::string& model, const std::string& part) const {
    cfg.e2e_from = root_.file(model);
    cfg.out = root_.file("dropped");
    std::ostringstream sink;
    try {
      train(cfg, sink);
      ADD_FAILURE() << "dropping " << part << " must be refused";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(root_.file(model) + " has " + part), std::string::npos) << e.what();
    }
  }

  sp::test::TempDir root_{"sp_trainer"};
  std::string data_;
};

TEST_F(TrainerTest, FramePhaseWritesTheModelAndIsDeterministic) {
  std::ostringstream sink;
  const TrainReport a = train(config("vanilla", "a"), sink);
  const TrainReport b = train(config("vanilla", "b"), sink);
  ASSERT_EQ(a.epochs.size(), 2u);
  for (const char* ext : {".pt", ".json", ".last.pt", ".log.csv", ".train.png"})
    EXPECT_TRUE(fs::exists(root_.path() / (std::string("a") + ext))) << ext;
  for (std::size_t e = 0; e < a.epochs.size(); ++e) {
    EXPECT_EQ(a.epochs[e].phase, "frames");
    EXPECT_EQ(a.epochs[e].train_loss, b.epochs[e].train_loss) << "epoch " << e;
    EXPECT_EQ(a.epochs[e].val_mae, b.epochs[e].val_mae) << "epoch " << e;
  }
  const LoadedModel m = load_model(root_.file("a"));
  EXPECT_EQ(m.card.net.arch, Arch::kVanilla);
  EXPECT_EQ(m.card.training.at("phases"), "frames");
  EXPECT_TRUE(std::isfinite(m.card.metrics.at("val_speed_mae_kph").get<double>()));
}

TEST_F(TrainerTest, RecurrentNetTakesOverTheVanillaFramePartAndTrainsItsHead) {
  std::ostringstream sink;
  train(config("vanilla", "v"), sink);
  TrainConfig c = config("lstm_lp", "r");
  c.init_from = root_.file("v");
  const TrainReport r = train(c, sink);
  ASSERT_EQ(r.epochs.size(), 2u);
  EXPECT_EQ(r.epochs.front().phase, "head");
  EXPECT_GT(r.epochs.front().train_lp, 0.0);  // lambda_p > 0 for lstm_lp and the term is logged
  // Measured here before the flip augmentation: train MSE 0.0122 -> 0.0010, validation MAE
  // 1.53 -> 0.38 kph over the 2 rounds.
  EXPECT_LT(r.epochs.back().train_mse, 0.5 * r.epochs.front().train_mse) << "the head learns";
  EXPECT_LT(r.epochs.back().val_mae, r.epochs.front().val_mae) << "and generalizes to the held-out sequence";

  LoadedModel v = load_model(root_.file("v"));
  LoadedModel l = load_model(root_.file("r"));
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

  // From a model of the same arch the head phase goes on from its head: with a vanishing
  // learning rate every weight, LSTM included, stays the given model's.
  TrainConfig w = config("lstm_lp", "w");
  w.init_from = root_.file("r");
  w.head_steps = 2;
  w.head_rounds = 1;
  w.head_lr = 1e-12;
  train(w, sink);
  auto wp = load_model(root_.file("w")).net.module()->named_parameters();
  int lstm = 0;
  for (const auto& p : lp) {
    ASSERT_NE(wp.find(p.key()), nullptr) << p.key();
    EXPECT_TRUE(torch::allclose(*wp.find(p.key()), p.value(), 0.0, 1e-6)) << p.key() << " was not taken";
    lstm += p.key().rfind("lstm.", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(lstm, 4);  // weight_ih, weight_hh, bias_ih, bias_hh
}

// A DAgger round's warm start: vanilla from a trained vanilla model goes on from its weights.
TEST_F(TrainerTest, AVanillaWarmStartTakesEveryWeightAndGoesOnFromThere) {
  std::ostringstream sink;
  const TrainReport cold = train(config("vanilla", "v"), sink);
  TrainConfig c = config("vanilla", "w");
  c.init_from = root_.file("v");
  c.epochs = 1;
  c.lr = 1e-9;  // a step that moves nothing: the first validation is the model's own
  const TrainReport warm = train(c, sink);
  ASSERT_EQ(warm.epochs.size(), 1u);
  EXPECT_NEAR(warm.epochs.front().val_mae, cold.epochs.back().val_mae, 1e-3)
      << "the warm start begins where the model it starts from ended";
  const LoadedModel v = load_model(root_.file("v"));
  const LoadedModel w = load_model(root_.file("w"));
  EXPECT_EQ(w.card.label_scale, v.card.label_scale);
  EXPECT_EQ(w.card.input.mean, v.card.input.mean);
  EXPECT_TRUE(w.card.training.contains("init_from_metrics"));

  TrainConfig lateral = config("lateral", "l");
  lateral.init_from = root_.file("v");
  try {
    train(lateral, sink);
    FAIL() << "a lateral warm start from a vanilla model must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lateral starts from a lateral model"), std::string::npos) << e.what();
  }
}

// A run killed right after any checkpoint (a phase's first epoch or round committed) and then
// resumed ends exactly where the uninterrupted run does: the same last weights, the same report.
TEST_F(TrainerTest, AResumedRunEndsWithTheWeightsOfTheUninterruptedOne) {
  std::ostringstream sink;
  const auto cfg = [&](const std::string& out) {
    TrainConfig c = config("lstm_lp", out);
    c.max_steps_per_epoch = 4;
    c.head_steps = 8;
    c.e2e_steps = 4, c.e2e_rounds = 2, c.e2e_window = 4, c.e2e_burn_in = 4, c.e2e_batch = 2, c.e2e_accum = 1;
    return c;
  };
  const TrainReport whole = train(cfg("whole"), sink);
  ASSERT_EQ(whole.epochs.size(), 6u);  // 2 frame epochs, 2 head rounds, 2 e2e rounds
  LoadedModel want = load_model(root_.file("whole.last"));
  struct Killed : std::runtime_error {
    Killed() : std::runtime_error("killed") {}
  };
  for (const char* phase : {"frames", "head", "e2e"}) {
    const std::string out = std::string("killed_") + phase;
    TrainConfig c = cfg(out);
    c.after_checkpoint = [&](const std::string& p, int done) {
      if (p == phase && done == 1) throw Killed();
    };
    EXPECT_THROW(train(c, sink), Killed) << phase;
    TrainConfig again = cfg(out);
    again.resume = true;
    std::ostringstream log;
    const TrainReport r = train(again, log);
    EXPECT_NE(log.str().find(std::string("resume: ") + phase + " phase"), std::string::npos) << log.str();
    ASSERT_EQ(r.epochs.size(), whole.epochs.size()) << phase;
    for (std::size_t e = 0; e < r.epochs.size(); ++e) {
      EXPECT_EQ(r.epochs[e].phase, whole.epochs[e].phase);
      EXPECT_EQ(r.epochs[e].train_loss, whole.epochs[e].train_loss) << phase << ": epoch " << e;
      EXPECT_EQ(r.epochs[e].val_mae, whole.epochs[e].val_mae) << phase << ": epoch " << e;
    }
    EXPECT_EQ(r.best_val_mae, whole.best_val_mae) << phase;
    LoadedModel got = load_model(root_.file(out + ".last"));
    const auto a = want.net.module()->named_parameters(), b = got.net.module()->named_parameters();
    ASSERT_EQ(a.size(), b.size());
    for (const auto& p : a) EXPECT_TRUE(torch::equal(p.value(), b[p.key()])) << phase << ": " << p.key();
  }
  TrainConfig none = cfg("never_ran");
  none.resume = true;
  const TrainReport fresh = train(none, sink);  // nothing to resume: a run from the start
  EXPECT_EQ(fresh.epochs.size(), whole.epochs.size());
}

TEST_F(TrainerTest, EndToEndPhaseLowersTheLossOfATinySequenceSet) {
  std::ostringstream sink;
  const TrainReport r = train(e2e_config("e", sink), sink);
  ASSERT_EQ(r.epochs.size(), 2u);
  for (const auto& e : r.epochs) EXPECT_EQ(e.phase, "e2e");
  // The bounds are the claim of the phase (the loss of the tiny set falls, the held-out error
  // improves on the start), not measured figures.
  EXPECT_LT(r.epochs.back().train_mse, 0.5 * r.epochs.front().train_mse) << "the loss goes down";
  EXPECT_GT(r.epochs.front().train_lp, 0.0) << "Lp is in the loss and logged";
  ASSERT_GE(r.e2e_start_val_mae, 0.0);
  EXPECT_LT(r.best_val_mae, r.e2e_start_val_mae) << "and the held-out sequence improves";
  EXPECT_GT(r.epochs.back().frames_per_s, 0.0);

  // The trunk was trained (unlike the head phase), and the saved model is the improved one.
  LoadedModel start = load_model(root_.file("h"));
  LoadedModel end = load_model(root_.file("e"));
  EXPECT_EQ(end.card.training.at("phases"), "e2e (e2e_from)");
  EXPECT_EQ(end.card.label_scale, start.card.label_scale);
  auto ep = end.net.module()->named_parameters();
  int changed = 0;
  for (const auto& p : start.net.module()->named_parameters())
    if (p.key().rfind("trunk.", 0) == 0 && !torch::equal(*ep.find(p.key()), p.value())) ++changed;
  EXPECT_EQ(changed, 2 * 7) << "every conv weight and bias moved";
  EXPECT_NEAR(end.card.metrics.at("val_speed_mae_kph").get<double>(), r.best_val_mae, 1e-9);
}

// --ego-weight on a net without the head: the head starts fresh, trains on the speed now with
// the rest end to end, and the card holds it and its held-out error.
TEST_F(TrainerTest, EndToEndWithAnEgoWeightTrainsANewEgoSpeedHead) {
  std::ostringstream sink;
  TrainConfig c = e2e_config("ego", sink);
  c.ego_weight = 1.0;
  const TrainReport r = train(c, sink);
  ASSERT_EQ(r.epochs.size(), 2u);
  EXPECT_NE(sink.str().find("ego-speed head MAE"), std::string::npos);
  const LoadedModel m = load_model(root_.file("ego"));
  EXPECT_TRUE(m.card.net.ego_head);
  EXPECT_EQ(m.card.training.at("ego_weight"), 1.0);
  EXPECT_EQ(m.card.parameter_count, m.card.net.parameter_count());
  const double start = m.card.metrics.at("e2e_start_val_ego_speed_mae_kph").get<double>();
  const double end = m.card.metrics.at("val_ego_speed_mae_kph").get<double>();
  EXPECT_LT(end, 0.5 * start) << "the fresh head learns the speed: " << start << " -> " << end << " kph";

  // Going on from it without the weight would drop the head: refused, naming the model.
  TrainConfig drop = c;
  drop.ego_weight = 0.0;
  expect_dropping_refused(drop, "ego", "an ego-speed head");
  TrainConfig vanilla = config("vanilla", "x");
  vanilla.ego_weight = 1.0;
  EXPECT_THROW(vanilla.validate(), std::invalid_argument);
  TrainConfig negative = config("lstm", "x");
  negative.ego_weight = -1.0;
  EXPECT_THROW(negative.validate(), std::invalid_argument);
}

TEST_F(TrainerTest, AMotionInputCarriesEachFramesDifferenceFromTheFrameBeforeItInItsSequence) {
  TrainingSetOptions so;
  so.val_fraction = 0.2;
  TrainingSet set = build_training_set({data_}, so);
  FrameCache cache(set, 1u << 24);
  ModelCard plain;
  plain.net = default_spec(Arch::kLstmLp);
  ModelCard motion = plain;
  motion.net.motion_input = true;
  const TrainSequence& seq = set.train.front();
  for (bool flip : {false, true}) {
    const torch::Tensor x3 = cache.inputs(seq, 0, 6, plain, 4, flip);
    const torch::Tensor x6 = cache.inputs(seq, 0, 6, motion, 4, flip);
    ASSERT_EQ(x3.sizes(), (std::vector<int64_t>{6, 3, 240, 300}));
    ASSERT_EQ(x6.sizes(), (std::vector<int64_t>{6, 6, 240, 300}));
    EXPECT_TRUE(torch::equal(x6.narrow(1, 0, 3), x3)) << "the frames themselves first";
    EXPECT_TRUE(torch::equal(x6[0].narrow(0, 3, 3), torch::zeros({3, 240, 300}))) << "a sequence's first frame";
    for (int64_t k = 1; k < 6; ++k) EXPECT_TRUE(torch::equal(x6[k].narrow(0, 3, 3), x3[k] - x3[k - 1])) << "frame " << k;
    EXPECT_GT(x6.narrow(1, 3, 3).abs().max().item<float>(), 0.0F) << "the ramp's frames differ";
    // A run that starts inside the sequence differences against the frame before it.
    EXPECT_TRUE(torch::equal(cache.inputs(seq, 3, 3, motion, 4, flip), x6.narrow(0, 3, 3)));
  }
  EXPECT_THROW((void)cache.inputs(seq, seq.frames.size() - 1, 2, motion, 4, false), std::out_of_range);
}

// --motion-input from a net without it widens the first conv with zero weights for the
// difference channels: the widened net computes what the source did, to the last bit of the
// conv sums' rounding.
TEST(TrainerWarmStart, AWidenedMotionInputStartsAsTheNetItCameFrom) {
  torch::manual_seed(4);
  Net plain(testing::tiny_spec(Arch::kLstm), 5.0F);
  NetSpec spec = testing::tiny_spec(Arch::kLstm);
  spec.motion_input = true;
  Net motion(spec, 0.0F);
  copy_parameters(plain, motion, {}, "test");
  const torch::Tensor w = motion.module()->named_parameters()["trunk.conv0.weight"];
  ASSERT_EQ(w.size(1), 6);
  EXPECT_TRUE(torch::equal(w.narrow(1, 3, 3), torch::zeros_like(w.narrow(1, 3, 3))));
  plain.module()->eval(), motion.module()->eval();
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({7, 3, 24, 30});
  auto [y3, s3] = plain.forward(x.unsqueeze(0));
  auto [y6, s6] = motion.forward(with_motion(x, torch::Tensor(), InputSpec{}).unsqueeze(0));
  EXPECT_LT((y3 - y6).abs().max().item<float>(), 1e-5F);
  // The other way would drop the difference weights: refused, naming the parameter.
  try {
    copy_parameters(motion, plain, {}, "test");
    ADD_FAILURE() << "a six-channel conv does not fit a three-channel one";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("trunk.conv0.weight"), std::string::npos) << e.what();
  }
}

// End to end with --motion-input from the plain head model: it starts where that model stands
// (its held-out error), trains the difference weights, and the runtime predictor streams what
// eval's sequence prediction gives on the same frames.
TEST_F(TrainerTest, EndToEndWithAMotionInputStartsAsItsSourceAndStreamsAsEvalPredicts) {
  std::ostringstream sink;
  TrainConfig c = e2e_config("mo", sink);
  c.motion_input = true;
  const TrainReport r = train(c, sink);
  const LoadedModel h = load_model(root_.file("h"));
  LoadedModel m = load_model(root_.file("mo"));
  EXPECT_TRUE(m.card.net.motion_input);
  EXPECT_EQ(m.card.training.at("motion_input"), true);
  EXPECT_EQ(m.card.parameter_count, m.card.net.parameter_count());
  EXPECT_NEAR(r.e2e_start_val_mae, h.card.metrics.at("val_speed_mae_kph").get<double>(), 1e-3)
      << "the widened net starts as the head model";
  // The frames' normalization is the head model's; the difference scale is fitted on the data
  // (the ramp's frames differ by a few grey levels, far below a frame's std).
  EXPECT_EQ(m.card.input.mean, h.card.input.mean);
  EXPECT_EQ(m.card.input.std, h.card.input.std);
  for (float s : m.card.input.motion_std) EXPECT_TRUE(s > 1e-3F && s < 0.5F) << s;
  const torch::Tensor w = m.net.module()->named_parameters()["trunk.conv0.weight"];
  EXPECT_GT(w.narrow(1, 3, 3).abs().max().item<float>(), 0.0F) << "the difference weights trained";

  TrainingSetOptions so;
  so.val_fraction = 0.2;
  const TrainingSet set = build_training_set({data_}, so);
  const TrainSequence& seq = set.val.front();
  LoadedModel eval_copy = load_model(root_.file("mo"));
  const std::vector<double> batch = predict_frames(eval_copy.net, eval_copy.card,
                                                   [&](std::size_t k) { return load_frame(set, seq.frames[k]); },
                                                   seq.frames.size(), /*chunk=*/5, nullptr);
  Predictor p = Predictor::load(root_.file("mo"));
  p.reset();
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const cv::Mat frame = load_frame(set, seq.frames[k]);
    EXPECT_NEAR(p.predict(frame), batch[k], 1e-4) << "frame " << k;
    const cv::Mat mask = p.explain(frame);
    EXPECT_EQ(mask.size(), frame.size());
  }

  // Going on from it without --motion-input would drop the difference weights: refused.
  TrainConfig drop = c;
  drop.motion_input = false;
  expect_dropping_refused(drop, "mo", "a motion input");
  TrainConfig lateral = config("lateral", "x");
  lateral.motion_input = true;
  EXPECT_THROW(lateral.validate(), std::invalid_argument);
}

// A label only motion explains: every frame is a crop of one noise texture, which slides 4 px a
// frame in the "moving" sequences (label 4 m/s) and stands in the others (0 m/s), so no single
// frame tells them apart. A per-frame net (vanilla) learns the mean; with the motion input it
// tells them apart, on sequences of another texture it never saw.
TEST_F(TrainerTest, AMotionInputLearnsWhatOnlyTheMotionBetweenFramesExplains) {
  const auto write = [&](const std::string& dir, std::uint64_t seed) {
    data::DatasetMeta meta;
    meta.id = "motion-" + std::to_string(seed);
    meta.track = "none";
    data::DatasetWriter w(dir, meta);
    cv::Mat texture(240, 320 + 4 * 40, CV_8UC3);
    cv::theRNG().state = seed;
    cv::randu(texture, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(texture, texture, {5, 5}, 1.5);
    for (int s = 0; s < 8; ++s) {
      const bool moving = s % 2 == 1;
      data::SequenceInfo info;
      info.lap = s + 1;
      w.begin_sequence(info);
      for (int k = 0; k < 32; ++k) {
        const int x0 = moving ? 4 * k : 4 * ((5 * s) % 32);  // standing: each sequence its own crop, held
        data::FrameLabel l;
        l.frame = k;
        l.t_s = 0.05 * k;
        l.speed_mps = l.label_speed_mps = l.target_speed_mps = moving ? 4.0 : 0.0;
        l.lap = s + 1;
        w.add_frame(texture(cv::Rect(x0, 0, 320, 240)).clone(), l);
      }
      w.end_sequence(false, "");
    }
  };
  write(root_.file("mtrain"), 11);
  write(root_.file("mtest"), 12);
  std::ostringstream sink;
  const auto mae_after_training = [&](const std::string& out, bool motion) {
    TrainConfig c = config("vanilla", out);
    c.data_dirs = {root_.file("mtrain")};
    c.zoom_stop = c.zero_cap = c.filtering = false;
    c.motion_input = motion;
    c.epochs = 6;
    c.patience = 6;
    train(c, sink);
    LoadedModel m = load_model(root_.file(out));
    TrainingSetOptions so;
    so.filtering = false;
    const TrainingSet test = build_training_set({root_.file("mtest")}, so);
    std::vector<TrainSequence> all = test.train;
    all.insert(all.end(), test.val.begin(), test.val.end());
    EXPECT_EQ(all.size(), 8u);
    double err = 0.0;
    int n = 0;
    for (const TrainSequence& seq : all) {
      const std::vector<double> y = predict_frames(m.net, m.card, [&](std::size_t k) { return load_frame(test, seq.frames[k]); },
                                                   seq.frames.size(), 16, nullptr);
      for (std::size_t k = 1; k < y.size(); ++k, ++n) err += std::abs(y[k] - seq.frames[k].label);  // frame 0 has no motion
    }
    return err / n;
  };
  const double plain = mae_after_training("mplain", false);
  const double motion = mae_after_training("mmotion", true);
  std::printf("held-out MAE: per-frame %.2f m/s, motion input %.2f m/s\n", plain, motion);
  EXPECT_GT(plain, 1.0) << "a single frame cannot tell 4 m/s from standing still";
  EXPECT_LT(motion, 0.5 * plain) << "the motion input can: " << plain << " -> " << motion << " m/s";
}

// Every frame looks the same and the label is 0 for a sequence's first 24 frames, 4 m/s after:
// only the time since the sequence began explains it. A head trained from zero states placed
// anywhere (burn-in) cannot tell frame 30 from frame 10; one trained from the state each window
// has at inference (state_from_start) can count, and the held-out sequence, streamed from its
// first frame as at inference, shows it.
TEST_F(TrainerTest, AHeadTrainedFromTheInferenceStateLearnsWhatOnlyTheTimeSinceTheStartExplains) {
  const std::string data = root_.file("clock");
  {
    data::DatasetMeta meta;
    meta.id = "clock";
    meta.track = "none";
    data::DatasetWriter w(data, meta);
    for (int s = 0; s < 6; ++s) {
      data::SequenceInfo info;
      info.lap = s + 1;
      w.begin_sequence(info);
      for (int k = 0; k < 64; ++k) {
        data::FrameLabel l;
        l.frame = k;
        l.t_s = 0.05 * k;
        l.speed_mps = l.label_speed_mps = l.target_speed_mps = k < 24 ? 0.0 : 4.0;
        l.lap = s + 1;
        w.add_frame(cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 120, 150)), l);
      }
      w.end_sequence(false, "");
    }
  }
  std::ostringstream sink;
  auto cfg = [&](const std::string& out) {
    TrainConfig c = config("vanilla", out);
    c.data_dirs = {data};
    c.zoom_stop = c.zero_cap = c.filtering = c.flip = c.sub_crop = false;
    c.max_steps_per_epoch = 1;
    c.epochs = 1;
    return c;
  };
  train(cfg("v"), sink);  // a per-frame part: every frame gives the same features
  auto head = [&](const std::string& out, bool from_start) {
    TrainConfig c = cfg(out);
    c.arch = "lstm";
    c.init_from = root_.file("v");
    c.head_steps = 1500;
    c.head_rounds = 3;
    c.head_lr = 1e-2;
    c.window = 16;
    c.batch = 16;
    c.state_from_start = from_start;
    return train(c, sink).best_val_mae;
  };
  const double burn_in = head("burn", false), from_start = head("start", true);
  // Measured here: burn-in 5.01 kph (train MSE 0.229), from the start 0.38 kph (0.027).
  EXPECT_LT(from_start, 0.5 * burn_in) << "burn-in " << burn_in << " kph, from the start " << from_start << " kph";
  EXPECT_EQ(load_model(root_.file("start")).card.training.at("state_from_start"), true);

  // End to end from that head: windows whose burn-in starts from a zero state teach the LSTM
  // that a fresh state is any frame; from the state over the frames before the burn-in (cached
  // features) they agree with inference.
  auto e2e = [&](const std::string& out, bool exact) {
    TrainConfig c = cfg(out);
    c.arch = "lstm";
    c.e2e_from = root_.file("start");
    c.e2e_steps = 20;
    c.e2e_rounds = 1;
    c.e2e_lr = 1e-3;
    c.e2e_window = 8;
    c.e2e_burn_in = 4;
    c.e2e_batch = 4;
    c.e2e_accum = 1;
    c.state_from_start = exact;
    return train(c, sink).epochs.back().val_mae;  // the round's own figure (OUT keeps the best)
  };
  const double e2e_burn = e2e("e2e_burn", false), e2e_start = e2e("e2e_start", true);
  // Measured here: from 0.38 kph, zero-state burn-in 1.96 kph after 20 steps, from the start 0.62.
  EXPECT_LT(e2e_start, 0.5 * e2e_burn) << "zero-state burn-in " << e2e_burn << " kph, from the start " << e2e_start;
}

TEST_F(TrainerTest, EndToEndOptionsAreRefusedWhereTheyCannotApply) {
  std::ostringstream sink;
  TrainConfig c = config("vanilla", "x");
  c.e2e_steps = 4;
  EXPECT_THROW(train(c, sink), std::invalid_argument);  // vanilla has no LSTM
  c = config("lstm", "x");
  c.e2e_from = root_.file("none");
  EXPECT_THROW(c.validate(), std::invalid_argument);  // --e2e-from without --e2e-steps
  c.e2e_steps = 4;
  c.e2e_window = 1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = config("lstm", "x");
  c.style = "calm";
  c.mix_styles = true;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = config("vanilla", "x");
  c.state_from_start = true;
  EXPECT_THROW(c.validate(), std::invalid_argument);  // no temporal head
  c = config("lstm_lp", "x");
  c.state_from_start = true;
  EXPECT_NO_THROW(c.validate());
}

TEST_F(TrainerTest, FlippedSampleIsTheMirrorImageWithTheCurvatureNegated) {
  TrainingSetOptions so;
  so.speed = false;  // LateralNet: the label is the curvature
  so.val_fraction = 0.2;
  TrainingSet set = build_training_set({data_}, so);
  FrameCache cache(set, 1u << 20);
  ModelCard card;
  card.net = default_spec(Arch::kLateral);
  InputSpec& in = card.input;
  in.frame_w = 320;
  in.frame_h = 240;
  FrameRef ref = set.train.front().frames.at(5);
  ref.label = 0.04F;  // a left turn
  const TrainSequence one{{ref}, "drive"};
  const int max_offset = in.frame_w - in.crop_w;
  for (int crop_x : {0, 7, max_offset}) {
    const torch::Tensor plain = cache.inputs(one, 0, 1, card, max_offset - crop_x, false)[0];
    const torch::Tensor flipped = cache.inputs(one, 0, 1, card, crop_x, true)[0];
    // Mirror then crop at x == crop at (max - x) then mirror: the columns reversed.
    EXPECT_TRUE(torch::allclose(flipped, plain.flip({2}))) << "crop " << crop_x;
  }
  EXPECT_FLOAT_EQ(learned_label(ref, /*speed=*/false, /*flipped=*/false), 0.04F);
  EXPECT_FLOAT_EQ(learned_label(ref, /*speed=*/false, /*flipped=*/true), -0.04F);
  // SpeedNet: the same frame mirrored keeps its speed label.
  EXPECT_FLOAT_EQ(learned_label(ref, /*speed=*/true, /*flipped=*/true), 0.04F);
}

TEST_F(TrainerTest, TheFrameCacheKeepsFramesInSlabsWithinItsBudgetAndReturnsWhatTheDatasetHolds) {
  TrainingSetOptions so;
  so.val_fraction = 0.2;
  TrainingSet set = build_training_set({data_}, so);
  const std::vector<FrameRef>& frames = set.train.front().frames;
  const data::Dataset& ds = set.datasets.at(frames.front().dataset);
  const std::size_t frame_bytes = 320 * 240 * 3;
  // Room for 2.5 frames: two are kept, the rest decoded every time; the slab never passes the budget.
  FrameCache cache(set, frame_bytes * 5 / 2);
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t k = 0; k < 6; ++k) {
      const cv::Mat got = cache.get(frames.at(k));
      const cv::Mat want = ds.frame(frames.at(k).seq, frames.at(k).frame);
      ASSERT_EQ(got.size(), want.size());
      EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0.0) << "pass " << pass << " frame " << k;
    }
  EXPECT_EQ(cache.bytes(), 2 * frame_bytes);
  EXPECT_EQ(cache.reserved_bytes(), frame_bytes * 5 / 2);
  // A large budget takes one slab of kSlabBytes for the first frames, not one allocation each.
  FrameCache big(set, std::size_t{1} << 30);
  for (std::size_t k = 0; k < 6; ++k) big.get(frames.at(k));
  EXPECT_EQ(big.bytes(), 6 * frame_bytes);
  EXPECT_EQ(big.reserved_bytes(), FrameCache::kSlabBytes);
}

TEST_F(TrainerTest, TheValidationMaeTheTrainerSelectsOnIsEvalsMaeOnTheValidationData) {
  const std::string val = root_.file("val");
  testing::write_synthetic_speed_dataset(val, 2, 40, "val-set");
  TrainConfig c = config("vanilla", "m");
  c.val_data = {val};
  c.val_max_frames = 0;
  std::ostringstream sink;
  const TrainReport r = train(c, sink);
  const LoadedModel m = load_model(c.out);
  EXPECT_EQ(m.card.data_ids, (std::vector<std::string>{"synthetic-speed"}));
  EXPECT_EQ(m.card.training.at("val_data"), nlohmann::json::array({"val-set"}));
  EXPECT_EQ(m.card.training.at("val_frames").get<int>(), 80);
  EvalOptions eo;
  eo.threads = 1;
  const auto e = evaluate({c.out}, {val}, eo, sink).at(0);
  EXPECT_NEAR(r.best_val_mae, e.overall.at("all").mae, 1e-3) << "the kept epoch scores on --val-data what eval scores";
  EXPECT_GT(r.best_val_mae, 0.0);
}

TEST(BurnInSampler, WindowsStayInsideAndBurnInIsClippedAtTheSequenceStart) {
  const std::vector<std::size_t> lengths{3, 20, 9};  // the first is shorter than a window
  const BurnInSampler s(lengths, 5, 6);
  ASSERT_FALSE(s.empty());
  std::mt19937_64 rng(3);
  std::vector<int> per_seq(3, 0);
  bool saw_clipped = false, saw_full = false;
  for (int i = 0; i < 2000; ++i) {
    const BurnInWindow w = s.draw(rng);
    ASSERT_NE(w.seq, 0u);
    ASSERT_LE(w.start + 5, lengths[w.seq]);
    ASSERT_EQ(w.burn, std::min<std::size_t>(6, w.start));
    saw_clipped = saw_clipped || w.burn < 6;
    saw_full = saw_full || w.burn == 6;
    ++per_seq[w.seq];
  }
  EXPECT_TRUE(saw_clipped && saw_full);
  // 16 starts in the 20-frame sequence against 5 in the 9-frame one.
  EXPECT_NEAR(per_seq[1] / 2000.0, 16.0 / 21.0, 0.04);
  EXPECT_TRUE(BurnInSampler({3, 4}, 5, 0).empty());
}

}  // namespace
}  // namespace sp::nets
