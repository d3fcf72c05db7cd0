// Where sequences are cut (docs/dataset_format.md): a sequence ends when the car has come to
// rest and keeps its stopped frames; the drive-away starts the next one (is_restart). A pure
// state machine over the measured speed, shared by `record`, `import` and the SpeedNet policy (runtime/net_policy.h).
#pragma once

namespace sp::data {

struct StopSegmenterConfig {
  double rest_below_mps = 0.05;    ///< at rest below this speed
  double moving_above_mps = 0.2;   ///< moving again above this (hysteresis)
};

class StopSegmenter {
 public:
  enum class Event { None, CameToRest, Departed };
  explicit StopSegmenter(StopSegmenterConfig cfg = {}) : cfg_(cfg) {}

  /// Feed one frame's speed. Departed is reported only after a rest that followed motion
  /// (standing at the start of a recording is not a stop).
  Event update(double speed_mps) {
    if (!at_rest_ && speed_mps < cfg_.rest_below_mps) {
      at_rest_ = true;
      return was_moving_ ? Event::CameToRest : Event::None;
    }
    if (at_rest_ && speed_mps > cfg_.moving_above_mps) {
      at_rest_ = false;
      const bool stop = was_moving_;
      was_moving_ = true;
      return stop ? Event::Departed : Event::None;
    }
    if (speed_mps > cfg_.moving_above_mps) was_moving_ = true;
    return Event::None;
  }
  [[nodiscard]] bool at_rest() const { return at_rest_; }

 private:
  StopSegmenterConfig cfg_;
  bool at_rest_ = true;
  bool was_moving_ = false;
};

}  // namespace sp::data
