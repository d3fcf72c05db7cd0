// Small synthetic sequences for the dataset and augmentation tests: flat-colour frames whose
// colour encodes the frame index, and labels following a given speed profile.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "nets/dataset/sequence.h"

namespace sp::data::test {

inline Sequence synthetic_sequence(const std::vector<double>& speeds_mps, const std::string& kind = "drive",
                                   bool ends_with_stop = false, const std::string& cause = "") {
  Sequence s;
  s.info.name = "seq_000000";
  s.info.kind = kind;
  s.info.ends_with_stop = ends_with_stop;
  s.info.stop_cause = cause;
  s.info.lap = 1;
  for (std::size_t k = 0; k < speeds_mps.size(); ++k) {
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(static_cast<double>(k % 256), 100, 50));
    cv::rectangle(img, {150, 110, 20, 20}, cv::Scalar(255, 255, 255), cv::FILLED);  // a centre marker
    s.frames.push_back(img);
    FrameLabel l;
    l.frame = static_cast<int>(k);
    l.t_s = 0.05 * static_cast<double>(k);
    l.speed_mps = speeds_mps[k];
    l.label_speed_mps = speeds_mps[std::min(k + 10, speeds_mps.size() - 1)];
    l.target_speed_mps = 5.0;
    l.stop_cause = cause;
    l.stop_dist_m = cause.empty() ? std::numeric_limits<double>::infinity() : 0.2;
    l.lap = 1;
    l.scenario_id = "B1T0L0";
    s.labels.push_back(l);
  }
  s.info.frames = static_cast<int>(s.labels.size());
  return s;
}

}  // namespace sp::data::test
