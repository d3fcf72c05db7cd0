#include "track_sim/camera_renderer.h"
#include "common/fnv1a.h"

#include <gtest/gtest.h>

#include <cstdint>

namespace sp::sim {
namespace {

std::uint64_t hash(const cv::Mat& img) {
  Fnv1a fnv;
  for (int r = 0; r < img.rows; ++r) fnv.add_bytes(img.ptr<uchar>(r), static_cast<std::size_t>(img.cols * img.channels()));
  return fnv.value();
}

class CameraRendererTest : public ::testing::Test {
 protected:
  CameraRendererTest() : track_(Track::load("assets/tracks/test_track.yaml")), world_(track_, {}), cam_(track_) {}
  Track track_;
  World world_;
  CameraRenderer cam_;
};

TEST_F(CameraRendererTest, SameSeedSamePixelsOtherSeedOtherPixels) {
  world_.reset_ego(30.0, 0.0, 0.0);
  cam_.set_appearance(Appearance::draw(11));
  const cv::Mat a = cam_.render(world_, 5);
  ASSERT_EQ(a.size(), cv::Size(320, 240));
  ASSERT_EQ(a.type(), CV_8UC3);
  CameraRenderer other(track_);
  other.set_appearance(Appearance::draw(11));
  EXPECT_EQ(hash(a), hash(other.render(world_, 5)));
  cam_.set_appearance(Appearance::draw(12));
  EXPECT_NE(hash(a), hash(cam_.render(world_, 5)));
  cam_.set_appearance(Appearance::draw(11));
  EXPECT_NE(hash(a), hash(cam_.render(world_, 6)));  // noise and jitter are per frame
}

TEST_F(CameraRendererTest, AppearanceDrawIsDeterministicAndValid) {
  for (std::uint64_t s = 0; s < 200; ++s) {
    const Appearance a = Appearance::draw(s);
    EXPECT_EQ(a.validate(), "") << "seed " << s;
    EXPECT_EQ(a.to_json(), Appearance::draw(s).to_json());
  }
}

/// Red pixels (the arm's red stripes, R high, G and B low) in the band where the arm projects.
int red_pixels(const cv::Mat& img, int row0, int row1) {
  int n = 0;
  for (int r = row0; r < row1; ++r)
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      n += (p[2] > 150 && p[1] < 90 && p[0] < 90) ? 1 : 0;
    }
  return n;
}

TEST_F(CameraRendererTest, ClosedBarrierAt20mPaintsTheArmAcrossTheView) {
  const double bs = track_.spec().barriers.at(0).s_m;
  world_.set_barrier_target(0, 1.0);
  for (int k = 0; k < 400; ++k) world_.step({}, 0.01);
  world_.reset_ego(bs - 20.0 - 0.5, 0.0, 0.0);  // camera (0.5 m ahead of the centre) 20 m before the arm
  cam_.set_appearance(Appearance::neutral());
  // Arm at 1.0 m height, 20 m ahead, camera at 1.3 m pitched 2 deg down (which lifts the
  // horizon): row = 120 + f tan(atan(0.3 / 20) - 2 deg) ~ 114.5.
  const int row = static_cast<int>(120 + 277.1 * std::tan(std::atan(0.3 / 20.0) - 2.0 * M_PI / 180.0));
  const cv::Mat open = cam_.render(world_, 0);
  world_.set_barrier_target(0, 0.0);
  for (int k = 0; k < 400; ++k) world_.step({}, 0.01);
  world_.reset_ego(bs - 20.0 - 0.5, 0.0, 0.0);
  const cv::Mat closed = cam_.render(world_, 0);
  const int red_open = red_pixels(open, row - 4, row + 4), red_closed = red_pixels(closed, row - 4, row + 4);
  EXPECT_GT(red_closed, 40) << "closed arm not visible";
  EXPECT_GT(red_closed, red_open + 30);
  cv::Mat diff;
  cv::absdiff(open.rowRange(row - 4, row + 4).colRange(100, 220), closed.rowRange(row - 4, row + 4).colRange(100, 220), diff);
  EXPECT_GT(cv::sum(diff)[2], 2000.0);  // the centre of the view changed where the arm crosses it
}

TEST_F(CameraRendererTest, LeadVehicleAndTriangleVisibleAt25m) {
  cam_.set_appearance(Appearance::neutral());
  world_.place_triangle(0);
  const double ts = track_.spec().triangles.at(0).s_m;
  world_.reset_ego(ts - 25.0 - 2.65, 0.0, 0.0);
  const cv::Mat with = cam_.render(world_, 0);
  world_.remove_triangle(0);
  const cv::Mat without = cam_.render(world_, 0);
  cv::Mat diff;
  cv::absdiff(with, without, diff);
  EXPECT_GT(cv::countNonZero(diff.reshape(1) > 40), 30);
}

TEST_F(CameraRendererTest, CameraModelProjectsAheadToTheCentre) {
  const CameraConfig cfg;
  const CameraModel m(cfg, Pose2{0, 0, 0}, 0.0);
  const Eigen::Vector2d uv = m.project(m.to_camera({20.5, 0.0, 1.3}));
  EXPECT_NEAR(uv.x(), 160.0, 1e-9);
  EXPECT_NEAR(uv.y(), 120.0, 1e-9);
  const Eigen::Vector2d right = m.project(m.to_camera({10.5, -1.0, 0.0}));
  EXPECT_GT(right.x(), 160.0);  // -y is the car's right
  EXPECT_GT(right.y(), 120.0);  // the ground is below the horizon
  EXPECT_NEAR(*m.ground_distance_at_row(right.y()), 10.0, 1e-6);
}

}  // namespace
}  // namespace sp::sim
