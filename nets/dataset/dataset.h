// Read-only access to a dataset directory (format: docs/dataset_format.md).
//
// Contract: open() validates everything but the JPEG contents up front — dataset.json,
// every listed sequence's sequence.json and labels.csv, row counts, that every frame file
// exists — and throws DatasetError(file, line, reason) on the first problem. Directories named
// *.partial (a crash mid-record) are skipped and listed by partial_sequences(). frame() decodes
// on demand and throws DatasetError on a missing or undecodable image.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "nets/dataset/types.h"

namespace sp::data {

class Dataset {
 public:
  static Dataset open(const std::string& dir);

  [[nodiscard]] const std::string& id() const { return meta_.id; }
  [[nodiscard]] const DatasetMeta& meta() const { return meta_; }
  [[nodiscard]] const std::string& dir() const { return dir_; }
  /// Number of sequences.
  [[nodiscard]] std::size_t size() const { return infos_.size(); }
  [[nodiscard]] std::size_t frame_count() const;
  [[nodiscard]] const SequenceInfo& info(std::size_t seq) const { return infos_.at(seq); }
  [[nodiscard]] const std::vector<FrameLabel>& labels(std::size_t seq) const { return labels_.at(seq); }
  /// BGR, camera size.
  [[nodiscard]] cv::Mat frame(std::size_t seq, std::size_t k) const;
  [[nodiscard]] std::string frame_path(std::size_t seq, std::size_t k) const;
  /// Names of the *.partial directories that were skipped.
  [[nodiscard]] const std::vector<std::string>& partial_sequences() const { return partial_; }

 private:
  std::string dir_;
  DatasetMeta meta_;
  std::vector<SequenceInfo> infos_;
  std::vector<std::vector<FrameLabel>> labels_;
  std::vector<std::string> partial_;
};

/// How many folder levels find_datasets() searches below a folder that is not a dataset.
inline constexpr int kMaxDatasetSearchDepth = 4;

/// The dataset directories that `dirs` stand for, as `train --data` takes them: a directory
/// holding a dataset.json is one dataset; any other directory stands for every dataset below it,
/// down to kMaxDatasetSearchDepth levels (what `record` writes for several tracks, and folders of
/// such records, e.g. DAgger's `generated/` and `replica/`), in path order, each once. A directory
/// with none below it, or a path that is not a directory, is kept as given, so that open() names
/// what is missing.
std::vector<std::string> find_datasets(const std::vector<std::string>& dirs);

}  // namespace sp::data
