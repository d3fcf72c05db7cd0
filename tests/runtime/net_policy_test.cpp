// NetSpeedPolicy at rest (runtime/net_policy.h): a SpeedNet without the motion input answers
// every frame from a zero state once the car has stood rest_reset_s (1 s), as at an episode
// start; one with the motion input carries its state and its last frame through the stop, so
// it sees what moves while the car stands. Tiny random nets, frames of noise, speed 0.
#include "runtime/net_policy.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nets/model_io.h"
#include "nets/predictor.h"
#include "nets/tiny_spec.h"
#include "support/temp_dir.h"

namespace sp::rt {
namespace {

constexpr int kFrames = 40;  // 2 s at 20 Hz: the first second streams, the second is past rest_reset_s

std::string save_tiny_speed_net(const std::string& path, bool motion_input) {
  torch::manual_seed(11);
  nets::NetSpec spec = nets::testing::tiny_spec(nets::Arch::kLstmLp);
  spec.input_w = 300;  // the camera's sub-crop of a 320 x 240 frame
  spec.input_h = 240;
  spec.motion_input = motion_input;
  nets::Net net(spec);
  {
    // The output layer starts near a constant (N(0, 0.01)); make the state matter, and keep the
    // output positive so the inference ReLU clamps nothing.
    torch::NoGradGuard no_grad;
    for (auto& p : net.module()->named_parameters()) {
      if (p.key() == "out.weight") p.value().normal_(0.0, 1.0);
      if (p.key() == "out.bias") p.value().fill_(5.0);
    }
  }
  nets::ModelCard card;
  card.output = "label_speed_mps";
  card.data_ids = {"synthetic"};
  nets::save_model(path, net, card);
  return path;
}

std::vector<cv::Mat> noise_frames() {
  cv::RNG rng(7);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < kFrames; ++i) {
    cv::Mat f(240, 320, CV_8UC3);
    rng.fill(f, cv::RNG::UNIFORM, 0, 256);
    frames.push_back(f);
  }
  return frames;
}

/// The policy's answers to `frames` with the car standing, one frame every 50 ms.
std::vector<double> at_rest(const std::string& model, const std::vector<cv::Mat>& frames) {
  NetSpeedPolicy policy(model, false);
  std::vector<double> out;
  PolicyContext ctx;
  ctx.vehicle.speed_mps = 0.0;
  for (int i = 0; i < kFrames; ++i) {
    ctx.t_s = 0.05 * i;
    out.push_back(policy.target_speed_mps(frames[static_cast<std::size_t>(i)], ctx));
  }
  return out;
}

/// The net streamed over `frames` from one reset, and each frame from a reset of its own.
struct Reference {
  std::vector<double> streamed, from_reset;
};
Reference reference(const std::string& model, const std::vector<cv::Mat>& frames) {
  auto net = nets::Predictor::load(model);
  Reference r;
  for (const auto& f : frames) r.streamed.push_back(net.predict(f));
  for (const auto& f : frames) net.reset(), r.from_reset.push_back(net.predict(f));
  return r;
}

/// Expects the policy's answers `got` to be `want`, frame by frame. The carried state must change
/// most frames' answer (streamed against from a reset), or the comparison shows nothing.
void expect_answers(const std::vector<double>& got, const std::vector<double>& want, const Reference& ref) {
  int differ = 0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    differ += std::abs(ref.streamed[k] - ref.from_reset[k]) > 1e-4;
    EXPECT_NEAR(got[k], want[k], 1e-5) << "frame " << k;
  }
  EXPECT_GT(differ, kFrames / 2);
}

TEST(NetSpeedPolicyAtRest, WithoutTheMotionInputAnswersFromAZeroStateAfterOneSecond) {
  sp::test::TempDir dir{"sp_net_policy"};
  const std::string model = save_tiny_speed_net(dir.file("plain"), false);
  const auto frames = noise_frames();
  const auto ref = reference(model, frames);
  // The frame at rest_reset_s (t = 1.0 s, frame 20) is the first answered from a zero state.
  std::vector<double> want(ref.streamed.begin(), ref.streamed.begin() + 20);
  want.insert(want.end(), ref.from_reset.begin() + 20, ref.from_reset.end());
  expect_answers(at_rest(model, frames), want, ref);
}

TEST(NetSpeedPolicyAtRest, WithTheMotionInputCarriesStateAndLastFrameThroughTheStop) {
  sp::test::TempDir dir{"sp_net_policy"};
  const std::string model = save_tiny_speed_net(dir.file("motion"), true);
  ASSERT_TRUE(nets::Predictor::load(model).card().net.motion_input);
  const auto frames = noise_frames();
  const auto ref = reference(model, frames);
  expect_answers(at_rest(model, frames), ref.streamed, ref);
}

}  // namespace
}  // namespace sp::rt
