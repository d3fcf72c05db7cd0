// Expert "perception": the privileged expert's target speed and path curvature stand in for
// SpeedNet's and LateralNet's outputs, produced at the camera rate with the inference latency
// a real network has. The fault harness measures the supervisor + controllers + vehicle, so
// the perception is perfect on purpose: what the matrix measures is the reaction to faults,
// not network errors.
//
// Contract: step() is called once per physics tick with the injected clock. A frame is
// captured every `frame_period_ticks` ticks (sequence 1, 2, ...; stamp = capture time; a
// content hash that changes every frame, as sensor noise makes a real image's hash do). The
// outputs computed from a frame are published `latency_ticks` later, stamped with the frame's
// capture time. Before the first publication the outputs are 0 stamped at 0. No clock, no RNG.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include "supervisor/camera_watchdog.h"
#include "supervisor/network_watchdog.h"

namespace sp::app {

struct PerceptionConfig {
  int frame_period_ticks = 5;  ///< 20 Hz camera at 100 Hz physics
  int latency_ticks = 5;       ///< 50 ms inference latency (one camera period)

  /// "" when usable, else the first problem naming the field.
  [[nodiscard]] std::string validate() const;
};

struct PerceptionSample {
  sup::FrameMeta frame;      ///< newest captured frame
  sup::NetworkOutputs nets;  ///< newest published outputs
};

class ExpertPerception {
 public:
  explicit ExpertPerception(PerceptionConfig config = {});  ///< throws std::invalid_argument

  /// One physics tick: capture a frame if due (computing "network" outputs from the expert's
  /// current target speed and curvature), publish outputs whose latency has elapsed.
  const PerceptionSample& step(double t_s, double expert_target_mps, double expert_curvature_1pm);

  [[nodiscard]] const PerceptionSample& latest() const { return sample_; }

 private:
  struct Pending {
    std::uint64_t publish_tick = 0;
    sup::NetworkOutputs nets;
  };
  PerceptionConfig config_;
  std::uint64_t tick_ = 0;
  std::deque<Pending> pending_;
  PerceptionSample sample_;
};

}  // namespace sp::app
