// The demo window's picture (1280x720 BGR), drawn from the stack's state each frame:
//
//   +------------------------------+------------------------+
//   | camera view (2x) + VBP mask  | minimap: car, objects, |
//   |                              | trajectory by speed    |
//   +------------------------------+------------------------+
//   | target vs actual speed (last 20 s)  | supervisor state, faults, recent events,
//   |                                     | tree branch, keys                        |
//
// Contract: draw() never throws on runtime values (non-finite numbers are shown as "--").
#pragma once

#include <opencv2/core.hpp>

#include <deque>
#include <string>

#include "runtime/sim/sim_run.h"
#include "track_sim/map_renderer.h"

namespace sp::hud {

struct HudConfig {
  int width_px = 1280;
  int height_px = 720;
  double chart_window_s = 20.0;
  std::size_t max_events = 5;
};

class Hud {
 public:
  Hud(const sim::Track& track, HudConfig config = {});
  /// Call every tick: collects the speed trace, trajectory (the car's pose in the world, as
  /// the simulator knows it: over CAN the app is not told it) and events.
  void observe(const rt::TickRecord& record, const Pose2& ego);
  /// The window image for the run's current state.
  [[nodiscard]] cv::Mat draw(const rt::SimRun& run) const;

 private:
  void draw_camera(cv::Mat& roi, const rt::SimRun& run) const;
  void draw_map(cv::Mat& roi, const rt::SimRun& run) const;
  void draw_chart(cv::Mat& roi) const;
  void draw_status(cv::Mat& roi, const rt::SimRun& run) const;

  HudConfig config_;
  sim::MapRenderer map_;
  struct Sample {
    double t_s, target_mps, speed_mps;
  };
  std::deque<Sample> trace_;
  cv::Mat trail_;  ///< the map with the trajectory so far (coloured by speed)
  Eigen::Vector2d last_xy_ = Eigen::Vector2d::Zero();
  bool have_last_ = false;
  std::deque<std::string> events_;
};

}  // namespace sp::hud
