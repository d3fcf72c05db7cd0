// The training set's plan (nets/training_set.h) on small synthetic datasets, without training:
// one driver style unless a mix is asked for; validation datasets are all validation, taken in
// turns, and never the training data.
#include "nets/training_set.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "nets/dataset/dataset_writer.h"
#include "nets/synthetic_dataset.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {

class TrainingSetPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = root_.file("data");
    testing::write_synthetic_speed_dataset(data_, 6, 48);  // six drive sequences of 48 frames
  }

  sp::test::TempDir root_{"sp_training_set"};
  std::string data_;
};

TEST_F(TrainingSetPlan, OneDriverStylePerTrainingSetUnlessAMixIsAskedFor) {
  const std::string mixed = root_.file("mixed");
  {
    data::DatasetMeta meta;
    meta.id = "synthetic-styles";
    data::DatasetWriter w(mixed, meta);
    for (int s = 0; s < 6; ++s) {
      data::SequenceInfo info;
      info.style = s % 2 == 0 ? "calm" : "sporty";
      info.lap = s + 1;
      w.begin_sequence(info);
      for (int k = 0; k < 4; ++k) {
        data::FrameLabel l;
        l.frame = k;
        l.speed_mps = l.label_speed_mps = 2.0 + s;
        w.add_frame(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(40 + 10 * s)), l);
      }
      w.end_sequence(false, "");
    }
  }
  TrainingSetOptions so;
  so.val_fraction = 0.34;
  try {
    build_training_set({mixed}, so);
    ADD_FAILURE() << "a style mix must be refused by default";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("calm, sporty"), std::string::npos) << e.what();
  }
  so.style = "sporty";
  const TrainingSet sporty = build_training_set({mixed}, so);
  EXPECT_EQ(sporty.train.size() + sporty.val.size(), 3u);
  for (const auto* part : {&sporty.train, &sporty.val})
    for (const auto& seq : *part) EXPECT_EQ(static_cast<int>(seq.frames.front().label) % 2, 1) << "sporty laps only";
  so.style = "wild";
  EXPECT_THROW(build_training_set({mixed}, so), std::invalid_argument);
  so.style.clear();
  so.mix_styles = true;
  const TrainingSet all = build_training_set({mixed}, so);
  EXPECT_EQ(all.train.size() + all.val.size(), 6u);
  EXPECT_EQ(all.styles, (std::vector<std::string>{"calm", "sporty"}));
}

TEST_F(TrainingSetPlan, ValidationDatasetsAreAllValidationRoundRobinAndNeverTheTrainingData) {
  const std::string va = root_.file("val_a"), vb = root_.file("val_b");
  testing::write_synthetic_speed_dataset(va, 3, 20, "val-a");
  testing::write_synthetic_speed_dataset(vb, 1, 30, "val-b");
  TrainingSetOptions so;
  so.val_dirs = {va, vb};
  const TrainingSet set = build_training_set({data_}, so);
  // Nothing of the training dataset is held out: its 6 drive sequences all train.
  std::size_t drives = 0;
  for (const auto& seq : set.train) {
    drives += seq.kind == "drive" ? 1 : 0;
    for (const auto& f : seq.frames) EXPECT_EQ(f.dataset, 0u);
  }
  EXPECT_EQ(drives, 6u);
  // Every validation sequence, whole, taking turns over the validation datasets (a frame
  // budget then covers both tracks): a, b, a, a.
  ASSERT_EQ(set.val.size(), 4u);
  const std::vector<std::uint32_t> order{1, 2, 1, 1};
  for (std::size_t i = 0; i < set.val.size(); ++i) {
    EXPECT_EQ(set.val[i].frames.front().dataset, order[i]) << i;
    EXPECT_EQ(set.val[i].frames.size(), order[i] == 1 ? 20u : 30u) << i;
  }
  EXPECT_EQ(set.val_frames(), 90u);
  EXPECT_EQ(set.ids(), (std::vector<std::string>{"synthetic-speed"}));
  EXPECT_EQ(set.val_ids(), (std::vector<std::string>{"val-a", "val-b"}));
  // Validating on the training data is refused, with the two paths.
  so.val_dirs = {va, data_};
  try {
    build_training_set({data_}, so);
    ADD_FAILURE() << "the training dataset as validation must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--val-data " + data_), std::string::npos) << e.what();
  }
}

// The ego-speed head learns the measured speed now, not the label (the speed 0.5 s later); the
// zoom-stop repeats show the car closing in at no logged speed, so they carry none (NaN).
TEST_F(TrainingSetPlan, EveryFrameCarriesTheSpeedNowAndZoomStopRepeatsCarryNone) {
  const std::string stops = root_.file("stops");
  {
    data::DatasetMeta meta;
    meta.id = "synthetic-stops";
    meta.track = "none";
    data::DatasetWriter w(stops, meta);
    for (int s = 0; s < 4; ++s) {
      data::SequenceInfo info;
      info.kind = "drive";
      info.lap = s + 1;
      w.begin_sequence(info);
      for (int k = 0; k < 40; ++k) {
        const double v = std::max(0.0, 6.0 - 0.2 * k);  // brakes to a stop at frame 30
        data::FrameLabel l;
        l.frame = k;
        l.t_s = 0.05 * k;
        l.speed_mps = v;
        l.label_speed_mps = std::max(0.0, v - 2.0);  // the speed 10 frames later
        l.stop_cause = "barrier";
        l.barrier_state = "closed";
        l.stop_dist_m = 0.1 * (40 - k);
        w.add_frame(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(100.0)), l);
      }
      w.end_sequence(true, "barrier");
    }
  }
  TrainingSetOptions so;
  so.val_dirs = {data_};
  so.augment.zero_cap.enabled = false;
  so.filtering = false;  // every restart after a barrier stop stays
  const TrainingSet set = build_training_set({stops}, so);
  std::size_t drives = 0, zooms = 0, unknown = 0;
  for (const auto& seq : set.train) {
    for (const auto& f : seq.frames) {
      if (f.zoom > 1.0F) {
        EXPECT_TRUE(std::isnan(f.ego)) << "a zoom-stop repeat";
        EXPECT_EQ(f.label, 0.0F);
        ++unknown;
        continue;
      }
      const double v = std::max(0.0, 6.0 - 0.2 * f.frame);
      EXPECT_NEAR(f.ego, v, 1e-6) << "frame " << f.frame;
      EXPECT_NEAR(f.label, std::max(0.0, v - 2.0), 1e-6) << "frame " << f.frame;
    }
    (seq.kind == "zoom_stop" ? zooms : drives) += 1;
  }
  EXPECT_EQ(drives, 4u);
  EXPECT_EQ(zooms, 4u) << "every barrier stop gets its zoom-stop copy";
  EXPECT_EQ(unknown, 4u * static_cast<std::size_t>(so.augment.zoom_stop.frames));
  for (const auto& seq : set.val)
    for (const auto& f : seq.frames) EXPECT_EQ(f.ego, f.label) << "the synthetic ramp's label is its speed";
}

}  // namespace
}  // namespace sp::nets
