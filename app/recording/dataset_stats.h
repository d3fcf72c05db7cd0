// `speedpilot dataset stats`: frame and sequence counts by kind, stops by cause, a text speed
// histogram, and a contact sheet of sample frames with their labels.
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nets/dataset/dataset.h"

namespace sp::rec {

struct DatasetStats {
  std::size_t sequences = 0;
  std::size_t frames = 0;
  std::map<std::string, std::size_t> sequences_by_kind;
  std::map<std::string, std::size_t> frames_by_kind;
  std::map<std::string, int> stops_by_cause;
  std::size_t restarts = 0;
  std::vector<std::size_t> speed_histogram;  ///< drive frames per 5 kph bin
  double duration_s = 0.0;                   ///< drive frames / camera rate
};

DatasetStats compute_stats(const data::Dataset& ds);
std::string format_stats(const data::Dataset& ds, const DatasetStats& s);
/// `count` frames spread evenly over the drive sequences (plus a few lateral_aug ones), 4 per
/// row, each captioned with speed, label and stop cause.
cv::Mat contact_sheet(const data::Dataset& ds, int count = 24);

}  // namespace sp::rec
