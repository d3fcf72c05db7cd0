// Writes a dataset directory sequence by sequence (format: docs/dataset_format.md).
//
// Contract: a sequence lives in seq_XXXXXX.partial/ until end_sequence() writes its
// sequence.json, renames it to seq_XXXXXX/ and rewrites dataset.json atomically; so a crash at
// any point leaves every finished sequence readable and the unfinished one marked .partial.
// The output directory must be new or empty: one that holds a dataset or any other file is
// refused (std::runtime_error) before anything is written, and the writer never removes a
// file or folder it did not create.
#pragma once

#include <fstream>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nets/dataset/types.h"

namespace sp::data {

class DatasetWriter {
 public:
  DatasetWriter(std::string dir, DatasetMeta meta, int jpeg_quality = 92);
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  /// Opens the next sequence; info.name is assigned here. Throws if one is already open.
  void begin_sequence(SequenceInfo info);
  /// Appends one BGR frame of the camera's size and its label (label.frame is assigned here).
  void add_frame(const cv::Mat& bgr, FrameLabel label);
  /// Closes the open sequence with its stop information; an empty sequence is discarded.
  void end_sequence(bool ends_with_stop, const std::string& stop_cause);
  /// Drops the open sequence (its .partial directory is removed).
  void abandon_sequence();

  [[nodiscard]] bool sequence_open() const { return open_; }
  [[nodiscard]] std::size_t frames_in_sequence() const { return static_cast<std::size_t>(current_.frames); }
  [[nodiscard]] const std::vector<std::string>& sequences() const { return finished_; }
  [[nodiscard]] std::size_t frames_written() const { return frames_total_; }
  [[nodiscard]] const std::string& dir() const { return dir_; }

 private:
  void write_index() const;

  std::string dir_;
  DatasetMeta meta_;
  int jpeg_quality_;
  std::vector<std::string> finished_;
  std::size_t next_index_ = 0;
  std::size_t frames_total_ = 0;
  bool open_ = false;
  SequenceInfo current_;
  std::string partial_dir_;
  std::ofstream labels_;
};

}  // namespace sp::data
