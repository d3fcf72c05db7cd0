// One suite per augmentation, on synthetic sequences with exact counts and labels.
#include <gtest/gtest.h>

#include <set>

#include "nets/dataset/augment_crop.h"
#include "nets/dataset/augment_filter.h"
#include "nets/dataset/augment_zero_cap.h"
#include "nets/dataset/augment_zoom_stop.h"
#include "synthetic.h"

namespace sp::data {
namespace {

TEST(ZoomStop, AppendsKZoomedFramesLabelledZero) {
  const Sequence s = test::synthetic_sequence({5, 4, 2, 0.5, 0.0}, "drive", true, "lead_vehicle");
  ZoomStopConfig cfg;
  const auto z = make_zoom_stop(s, cfg);
  ASSERT_TRUE(z.has_value());
  EXPECT_EQ(z->info.kind, "zoom_stop");
  ASSERT_EQ(z->labels.size(), 5u + 20u);
  ASSERT_EQ(z->frames.size(), 25u);
  EXPECT_EQ(z->info.frames, 25);
  for (std::size_t k = 5; k < 25; ++k) {
    EXPECT_EQ(z->labels[k].label_speed_mps, 0.0);
    EXPECT_EQ(z->labels[k].frame, static_cast<int>(k));
    EXPECT_NEAR(z->labels[k].t_s, 0.2 + 0.05 * static_cast<double>(k - 4), 1e-9);
  }
  // The centre marker (20 px) grows with the zoom: 1.6 x at the last frame.
  auto marker_width = [](const cv::Mat& img) {
    int n = 0;
    for (int u = 0; u < img.cols; ++u) n += img.at<cv::Vec3b>(120, u)[1] > 200 ? 1 : 0;
    return n;
  };
  EXPECT_EQ(marker_width(z->frames[4]), 20);
  EXPECT_NEAR(marker_width(z->frames[24]), 32, 1);
  EXPECT_LT(marker_width(z->frames[10]), marker_width(z->frames[20]));
}

TEST(ZoomStop, ZoomsTheLastFrameWhileTheCauseStillBinds) {
  Sequence s = test::synthetic_sequence({5, 2, 0, 0, 0, 0}, "drive", true, "barrier");
  for (auto& l : s.labels) l.barrier_state = "closed";
  s.labels[3].barrier_state = "opening";  // the arm starts to swing open at frame 3 ...
  s.labels[4].stop_cause = "";            // ... and no longer binds from frame 4
  s.labels[5].stop_cause = "";
  const auto z = make_zoom_stop(s, ZoomStopConfig{});
  ASSERT_TRUE(z.has_value());
  EXPECT_EQ(z->labels.size(), 3u + 20u);
  EXPECT_EQ(z->frames[3].at<cv::Vec3b>(0, 0)[0], 2);  // the zoom starts from frame 2 (colour 2)
  EXPECT_NEAR(z->labels[3].t_s, 0.10 + 0.05, 1e-9);
}

TEST(ZoomStop, OnlyStopsBehindObstacles) {
  ZoomStopConfig cfg;
  EXPECT_FALSE(make_zoom_stop(test::synthetic_sequence({5, 4}, "drive", false, ""), cfg));
  EXPECT_FALSE(make_zoom_stop(test::synthetic_sequence({1, 0}, "lateral_aug", true, "barrier"), cfg));
  cfg.enabled = false;
  EXPECT_FALSE(make_zoom_stop(test::synthetic_sequence({1, 0}, "drive", true, "barrier"), cfg));
}

TEST(ZeroCap, CapsEveryStoppedRunToM) {
  // 3 moving, 15 stopped, 2 moving, 4 stopped.
  std::vector<double> v(3, 2.0);
  v.insert(v.end(), 15, 0.0);
  v.insert(v.end(), 2, 1.0);
  v.insert(v.end(), 4, 0.05);
  const Sequence s = test::synthetic_sequence(v);
  ZeroCapConfig cfg;  // M = 10
  const Sequence c = cap_zero_speed(s, cfg);
  EXPECT_EQ(c.labels.size(), 3u + 10u + 2u + 4u);
  EXPECT_EQ(c.frames.size(), c.labels.size());
  EXPECT_DOUBLE_EQ(c.labels[13].speed_mps, 1.0);      // the run was cut after 10 frames
  EXPECT_NEAR(c.labels[13].t_s, 0.05 * 18, 1e-9);     // original time kept
  EXPECT_EQ(c.labels[13].frame, 13);                  // renumbered
  cfg.max_frames = 2;
  EXPECT_EQ(cap_zero_speed(s, cfg).labels.size(), 3u + 2u + 2u + 2u);
  cfg.enabled = false;
  EXPECT_EQ(cap_zero_speed(s, cfg).labels.size(), v.size());
}

TEST(SubCrop, OffsetConstantWithinSequenceVaryingAcrossEpochs) {
  for (std::size_t seq = 0; seq < 20; ++seq) {
    std::set<int> per_epoch;
    for (int epoch = 0; epoch < 12; ++epoch) {
      const int o = crop_offset(42, epoch, seq);
      EXPECT_GE(o, 0);
      EXPECT_LE(o, 20);
      EXPECT_EQ(o, crop_offset(42, epoch, seq));  // a pure function: every frame of seq gets it
      per_epoch.insert(o);
    }
    EXPECT_GE(per_epoch.size(), 4u) << "sequence " << seq;
  }
  std::set<int> across;
  for (std::size_t seq = 0; seq < 50; ++seq) across.insert(crop_offset(42, 0, seq));
  EXPECT_GE(across.size(), 10u);
  EXPECT_NE(crop_offset(1, 0, 0) * 1000 + crop_offset(1, 0, 1), crop_offset(2, 0, 0) * 1000 + crop_offset(2, 0, 1));
}

TEST(SubCrop, CropsColumns) {
  cv::Mat img(240, 320, CV_16UC1);
  for (int u = 0; u < 320; ++u) img.col(u).setTo(u);
  const cv::Mat c = lateral_sub_crop(img, 7);
  ASSERT_EQ(c.size(), cv::Size(300, 240));
  EXPECT_EQ(c.at<std::uint16_t>(0, 0), 7);
  EXPECT_EQ(c.at<std::uint16_t>(239, 299), 306);
  EXPECT_EQ(centre_sub_crop(img).at<std::uint16_t>(0, 0), 10);
  EXPECT_THROW(lateral_sub_crop(img, 21), std::invalid_argument);
}

TEST(Filter, DropsRestartWhenTheBarrierLeftTheView) {
  FilterConfig cfg;
  // min visible distance for the barrier: 2.4 / tan 30 = 4.16 m from the camera.
  EXPECT_NEAR(min_visible_distance_m("barrier", cfg), 4.157, 1e-3);
  Sequence stop = test::synthetic_sequence({3, 1, 0}, "drive", true, "barrier");
  Sequence restart = test::synthetic_sequence({0.3, 1, 2});
  restart.info.is_restart = true;
  std::vector<SequenceInfo> infos{stop.info, restart.info};
  // Stopped at the stop point: camera 0 + 3 + 1.65 = 4.65 m from the arm: visible, kept.
  stop.labels.back().stop_dist_m = 0.0;
  EXPECT_EQ(keep_sequences(infos, {stop.labels, restart.labels}, cfg), (std::vector<bool>{true, true}));
  // Crept 1 m past the stop point (stop_dist clamps at 0, so model it with a smaller gap).
  cfg.barrier_gap_m = 2.0;
  EXPECT_EQ(keep_sequences(infos, {stop.labels, restart.labels}, cfg), (std::vector<bool>{true, false}));
  cfg.drop_hidden_restarts = false;
  EXPECT_EQ(keep_sequences(infos, {stop.labels, restart.labels}, cfg), (std::vector<bool>{true, true}));
}

TEST(Filter, LeadVehicleRestartsAlwaysKept) {
  FilterConfig cfg;
  Sequence stop = test::synthetic_sequence({3, 0}, "drive", true, "lead_vehicle");
  Sequence restart = test::synthetic_sequence({0.5, 1});
  restart.info.is_restart = true;
  EXPECT_EQ(keep_sequences({stop.info, restart.info}, {stop.labels, restart.labels}, cfg), (std::vector<bool>{true, true}));
}

TEST(Filter, DropsAccelerationFramesOnceTheCauseIsBehind) {
  FilterConfig cfg;
  // Restart from a barrier stop at the stop point: the cause leaves the view after
  // 4.65 - 4.157 = 0.49 m. Speeds (m/s) at 20 Hz; target 5 m/s, done at 4.5 m/s.
  std::vector<double> v{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.6, 5.0};
  Sequence r = test::synthetic_sequence(v);
  r.info.is_restart = true;
  const auto keep = inferable_frames(r.info, r.labels, "barrier", 0.0, cfg);
  // Travel: 0.0125, 0.05, 0.1125, 0.2, 0.3125, 0.45, 0.6125 (frame 7, hidden) ... frame 9 reaches 4.6 >= 4.5.
  EXPECT_EQ(keep, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 9, 10}));
  r.info.is_restart = false;
  EXPECT_EQ(inferable_frames(r.info, r.labels, "barrier", 0.0, cfg).size(), v.size());
}

TEST(AugmentConfig, ValidateNamesTheField) {
  AugmentConfig c;
  EXPECT_EQ(c.validate(), "");
  c.zoom_stop.max_zoom = 0.5;
  EXPECT_NE(c.validate().find("zoom_stop.max_zoom"), std::string::npos);
  c = {};
  c.zero_cap.max_frames = 0;
  EXPECT_NE(c.validate().find("zero_cap.max_frames"), std::string::npos);
}

}  // namespace
}  // namespace sp::data
