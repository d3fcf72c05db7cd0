// `speedpilot import`: a real car's recording (a video file + a timestamped speed log) in the
// dataset format (source "import"), so real data trains exactly like simulated data.
//
// Speed log (speed_log.h): CSV with the header `t_s,speed_mps`, strictly increasing t_s, any
// rate, bounded; it is linearly interpolated to the frame times t = k / fps (+ time_offset_s). Frames outside the
// log's time range are dropped. label_speed_mps is the logged speed at t + 0.5 s (held at the
// end), accel_mps2 its central difference. Sequences are cut at stops as in `record`.
#pragma once

#include <string>
#include <vector>

#include "app/recording/speed_log.h"

namespace sp::rec {

struct ImportOptions {
  double fps = 0.0;            ///< 0: from the container
  double time_offset_s = 0.0;  ///< video time 0 in the log's clock
  double label_horizon_s = 0.5;
};

struct ImportSummary {
  std::size_t frames = 0;
  std::size_t dropped = 0;
  std::size_t sequences = 0;
  std::string id;
};

ImportSummary import_video(const std::string& video, const std::string& speed_log, const std::string& out_dir,
                           const ImportOptions& options = {});

}  // namespace sp::rec
