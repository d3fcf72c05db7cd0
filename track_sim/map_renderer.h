// Top-down map pictures: the track (asphalt, markings, areas, cones, jersey barriers, barrier and
// stop sign, triangle slots, start/finish) and optionally a run's trajectory coloured by speed.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "track_sim/run_summary.h"
#include "track_sim/track.h"

namespace sp::sim {

struct MapStyle {
  double px_per_m = 10.0;
  double margin_m = 8.0;
  double max_speed_kph = 40.0;  ///< top of the colour scale
};

class MapRenderer {
 public:
  explicit MapRenderer(const Track& track, MapStyle style = {});

  /// The static track picture (cached; copy before drawing on it).
  [[nodiscard]] const cv::Mat& background() const { return background_; }
  /// Track + trajectory coloured by speed + colour bar + title.
  [[nodiscard]] cv::Mat render(const std::vector<TrajectorySample>& trajectory,
                               const std::string& title) const;
  /// World (m) -> image pixel.
  [[nodiscard]] cv::Point2f to_px(const Eigen::Vector2d& p) const;
  [[nodiscard]] double px_per_m() const { return style_.px_per_m; }

 private:
  void draw_track(cv::Mat& img) const;

  const Track& track_;
  MapStyle style_;
  Eigen::Vector2d min_;
  Eigen::Vector2d max_;
  cv::Mat background_;
};

/// Colour (BGR) for a speed on the map's scale.
cv::Scalar speed_colour(double speed_kph, double max_kph);

}  // namespace sp::sim
