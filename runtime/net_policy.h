// The network policies: SpeedNet (target speed, streaming LSTM state) and LateralNet
// (curvature) through nets/'s torch-free Predictor. They see the camera frame only (never the
// ground truth in PolicyContext).
//
// Contract: the constructors throw (nets::ModelError) when a model cannot be loaded; the
// predict calls never throw: a frame the model rejects, or any error inside it, yields NaN,
// which the supervisor's network watchdog turns into a fault. With explain enabled the speed
// policy computes the VisualBackProp mask of every frame it sees (for the HUD).
//
// Episodes: the datasets cut a sequence where the car comes to rest and start the next one,
// from a zero LSTM state, at the drive-away (nets/dataset/stop_segmenter.h). No training
// window therefore holds a stop followed by a restart, and a carried state that has seen the
// car stop keeps predicting 0 after the cause is gone (a 100-lap run stood 200 s at an open
// barrier). So once the car has been at rest (StopSegmenter) for rest_reset_s, SpeedNet
// answers every frame from a zero state — "would an episode start here?" — until it moves.
// Not a SpeedNet with a motion input (`train --motion-input`): it sees what moves while it
// stands (a barrier opening, a lead car pulling away) only in the difference of consecutive
// frames and what its state carries of them, and a reset every frame shows it a still world
// (measured: with the reset 17 of 100 replica laps stood 30 s at an opened barrier until the
// takeover, without it 5; docs/results.md, "A motion input learned from the start").
#pragma once

#include <memory>
#include <string>

#include "nets/dataset/stop_segmenter.h"
#include "runtime/policy.h"

namespace sp::nets {
class Predictor;
}

namespace sp::rt {

class NetSpeedPolicy final : public SpeedPolicy {
 public:
  NetSpeedPolicy(const std::string& model, bool explain);
  ~NetSpeedPolicy() override;
  double target_speed_mps(const cv::Mat& frame, const PolicyContext& ctx) override;
  void reset() override;
  [[nodiscard]] cv::Mat explain_mask() const override { return mask_; }
  [[nodiscard]] const char* name() const override { return "SpeedNet"; }

 private:
  std::unique_ptr<nets::Predictor> net_;
  bool explain_;
  cv::Mat mask_;
  data::StopSegmenter rest_;
  double rest_since_s_ = -1.0;  ///< stamp of the frame the car came to rest at (< 0: moving)
  static constexpr double kRestResetS = 1.0;
};

class NetLateralPolicy final : public LateralPolicy {
 public:
  explicit NetLateralPolicy(const std::string& model);
  ~NetLateralPolicy() override;
  double curvature_1pm(const cv::Mat& frame, const PolicyContext& ctx) override;
  void reset() override;
  [[nodiscard]] const char* name() const override { return "LateralNet"; }

 private:
  std::unique_ptr<nets::Predictor> net_;
};

}  // namespace sp::rt
