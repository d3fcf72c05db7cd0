// Predictor: a loaded SpeedNet or LateralNet behind a torch-free interface, for the live loop,
// the demo HUD and the commands. The app never includes torch.
//
//   auto net = sp::nets::Predictor::load("assets/models/speednet");   // throws ModelError
//   net.reset();                                  // episode start
//   float v_mps = net.predict(frame_bgr);         // carries the LSTM state frame to frame
//   cv::Mat mask = net.explain(frame_bgr);        // VisualBackProp, CV_32F in [0,1]
//
// Contract:
//  - predict() returns the card's output in SI units (label_speed_mps: m/s, curvature_1pm: 1/m)
//    and advances the recurrent state; reset() clears it (vanilla/lateral: no state, no-op).
//    A motion-input SpeedNet (NetSpec::motion_input) also keeps the last frame, whose
//    difference the next frame's input carries; reset() forgets it (the next frame: zero
//    difference, as a training sequence's first frame).
//  - explain() runs the conv trunk only and changes nothing; it returns a frame-sized
//    (frame_w x frame_h) mask, pixels outside the centred sub-crop 0. For a motion input it
//    differences against the frame before the last predict()'s, so explain(frame) right after
//    predict(frame) shows what that prediction saw.
//  - Frames must be 8-bit BGR of the card's frame size: anything else throws
//    std::invalid_argument (a wiring error, caught at the first frame). A non-finite output is
//    returned as is, for the caller's fault handling.
//  - load(threads) sets torch's intra-op thread count, which is process-wide.
#pragma once

#include <opencv2/core.hpp>

#include <memory>
#include <string>

#include "nets/model_card.h"

namespace sp::nets {

class Predictor {
 public:
  static Predictor load(const std::string& model, int threads = 1);
  Predictor(Predictor&&) noexcept;
  Predictor& operator=(Predictor&&) noexcept;
  ~Predictor();

  [[nodiscard]] const ModelCard& card() const;
  float predict(const cv::Mat& bgr);
  void reset();
  [[nodiscard]] cv::Mat explain(const cv::Mat& bgr) const;

 private:
  struct Impl;
  explicit Predictor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sp::nets
