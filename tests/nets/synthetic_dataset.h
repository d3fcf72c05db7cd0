// A small synthetic SpeedNet dataset whose frame brightness encodes the speed label: `sequences`
// drive sequences of `frames` frames, a speed ramp each (1 .. ~10 m/s), a red disc that moves
// with the sequence index. Shared by the trainer's tests and the data-parallel tests.
#pragma once

#include <opencv2/imgproc.hpp>

#include <string>

#include "nets/dataset/dataset_writer.h"

namespace sp::nets::testing {

inline void write_synthetic_speed_dataset(const std::string& dir, int sequences = 6, int frames = 48,
                                          const std::string& id = "synthetic-speed") {
  data::DatasetMeta meta;
  meta.id = id;
  meta.track = "none";
  data::DatasetWriter w(dir, meta);
  for (int s = 0; s < sequences; ++s) {
    data::SequenceInfo info;
    info.kind = "drive";
    info.lap = s + 1;
    w.begin_sequence(info);
    for (int k = 0; k < frames; ++k) {
      const double v = 1.0 + 0.15 * k + 0.3 * s;  // 1 .. 9.6 m/s for 6 x 48
      cv::Mat img(240, 320, CV_8UC3, cv::Scalar::all(20.0 + 24.0 * v));
      cv::circle(img, {160 + 6 * s, 120}, 20, cv::Scalar(0, 0, 255), cv::FILLED);
      data::FrameLabel l;
      l.frame = k;
      l.t_s = 0.05 * k;
      l.speed_mps = v;
      l.label_speed_mps = v;
      l.target_speed_mps = v;
      l.lap = s + 1;
      w.add_frame(img, l);
    }
    w.end_sequence(false, "");
  }
}

}  // namespace sp::nets::testing
