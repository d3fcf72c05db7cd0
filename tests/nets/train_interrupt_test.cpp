// Ctrl-C in `train` (TrainConfig::should_stop, issue 15 "nothing lost"): the epoch that was
// running is validated and checkpointed, train() returns with report.interrupted, and the model
// written so far loads.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "nets/dataset/dataset_writer.h"
#include "nets/model_io.h"
#include "nets/trainer.h"
#include "support/temp_dir.h"

namespace sp::nets {
namespace {
namespace fs = std::filesystem;

TEST(TrainInterrupt, AStopMidEpochKeepsTheEpochsWorkAndReturns) {
  const sp::test::TempDir root{"sp_train_interrupt"};
  const std::string data_dir = root.file("data");
  {
    data::DatasetMeta meta;
    meta.id = "synthetic-lateral";
    data::DatasetWriter w(data_dir, meta);
    for (int s = 0; s < 4; ++s) {
      data::SequenceInfo info;
      info.lap = s + 1;
      w.begin_sequence(info);
      for (int k = 0; k < 24; ++k) {
        cv::Mat img(240, 320, CV_8UC3, cv::Scalar::all(40.0 + 7.0 * k));
        data::FrameLabel l;
        l.t_s = 0.05 * k;
        l.speed_mps = l.label_speed_mps = 3.0;
        l.curvature_1pm = 0.01 * (k - 12);
        l.lap = s + 1;
        w.add_frame(img, l);
      }
      w.end_sequence(false, "");
    }
  }
  TrainConfig c;
  c.data_dirs = {data_dir};
  c.arch = "lateral";
  c.out = root.file("lat");
  c.epochs = 4;
  c.frame_batch = 4;
  c.max_steps_per_epoch = 10;
  c.threads = 1;
  c.val_fraction = 0.25;
  int polls = 0;
  c.should_stop = [&] { return ++polls > 13; };  // epoch 1 runs 10 steps, epoch 2 is cut after 3
  std::ostringstream progress;
  const TrainReport r = train(c, progress);
  EXPECT_TRUE(r.interrupted);
  ASSERT_EQ(r.epochs.size(), 2u);  // the cut-short epoch was validated and logged
  EXPECT_TRUE(std::isfinite(r.epochs[1].train_loss));
  EXPECT_TRUE(fs::exists(c.out + ".last.pt"));
  const LoadedModel best = load_model(c.out);  // the best of the two epochs, a consistent pair
  EXPECT_EQ(best.card.net.arch, Arch::kLateral);
  EXPECT_EQ(load_model(c.out + ".last").card.metrics.at("epoch").get<int>(), 2);
}

}  // namespace
}  // namespace sp::nets
