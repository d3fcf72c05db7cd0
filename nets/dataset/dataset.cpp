#include "nets/dataset/dataset.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/labels_csv.h"
#include "nets/dataset/metadata_json.h"

namespace sp::data {
namespace fs = std::filesystem;

Dataset Dataset::open(const std::string& dir) {
  if (!fs::is_directory(dir)) throw DatasetError(dir, 0, "not a directory");
  Dataset d;
  d.dir_ = dir;
  const std::string index_path = (fs::path(dir) / "dataset.json").string();
  if (!fs::exists(index_path)) throw DatasetError(index_path, 0, "missing (not a dataset directory)");
  DatasetIndex index = parse_dataset_json(index_path);
  d.meta_ = index.meta;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && e.path().extension() == ".partial") d.partial_.push_back(e.path().filename().string());
  std::sort(d.partial_.begin(), d.partial_.end());
  std::size_t total = 0;
  for (const std::string& name : index.sequences) {
    const fs::path sdir = fs::path(dir) / name;
    if (!fs::is_directory(sdir))
      throw DatasetError(index_path, 0, "lists sequence '" + name + "' but " + sdir.string() + " does not exist");
    SequenceInfo info = parse_sequence_json((sdir / "sequence.json").string());
    if (info.name != name)
      throw DatasetError((sdir / "sequence.json").string(), 0,
                         "name: '" + clip(info.name) + "' does not match its directory");
    const std::string csv = (sdir / "labels.csv").string();
    std::vector<FrameLabel> labels = read_labels_csv(csv);
    if (static_cast<int>(labels.size()) != info.frames)
      throw DatasetError(csv, static_cast<int>(labels.size()) + 1,
                         "has " + std::to_string(labels.size()) + " rows but sequence.json says " +
                             std::to_string(info.frames) + " frames");
    total += labels.size();
    if (total > Limits::kMaxDatasetFrames)
      throw DatasetError(index_path, 0, "more than " + std::to_string(Limits::kMaxDatasetFrames) +
                                            " frames in all (refused)");
    d.infos_.push_back(std::move(info));
    d.labels_.push_back(std::move(labels));
    const std::size_t seq = d.infos_.size() - 1;
    for (std::size_t k = 0; k < d.labels_[seq].size(); ++k) {
      const std::string p = d.frame_path(seq, k);
      if (!fs::exists(p)) throw DatasetError(p, 0, "missing frame (labels.csv row " + std::to_string(k + 2) + ")");
    }
  }
  return d;
}

std::size_t Dataset::frame_count() const {
  std::size_t n = 0;
  for (const auto& l : labels_) n += l.size();
  return n;
}

std::string Dataset::frame_path(std::size_t seq, std::size_t k) const {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.jpg", k);
  return (fs::path(dir_) / infos_.at(seq).name / "frames" / name).string();
}

cv::Mat Dataset::frame(std::size_t seq, std::size_t k) const {
  if (k >= labels_.at(seq).size()) throw std::out_of_range("Dataset::frame: index out of range");
  const std::string p = frame_path(seq, k);
  cv::Mat img = cv::imread(p, cv::IMREAD_COLOR);
  if (img.empty()) throw DatasetError(p, 0, "missing or undecodable image");
  if (img.cols != meta_.camera.width || img.rows != meta_.camera.height)
    throw DatasetError(p, 0, "image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                 ", dataset camera is " + std::to_string(meta_.camera.width) + "x" +
                                 std::to_string(meta_.camera.height));
  return img;
}

namespace {

bool is_dataset(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "dataset.json", ec);
}

// Every dataset at most `depth` levels below `dir` (not `dir` itself), in path order.
void datasets_below(const fs::path& dir, int depth, std::vector<std::string>& out) {
  if (depth <= 0) return;
  std::error_code ec;
  std::vector<fs::path> subdirs;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_directory(ec) && it->path().extension() != ".partial") subdirs.push_back(it->path());
  std::sort(subdirs.begin(), subdirs.end());
  for (const fs::path& d : subdirs) {
    if (is_dataset(d))
      out.push_back(d.string());
    else
      datasets_below(d, depth - 1, out);
  }
}

}  // namespace

std::vector<std::string> find_datasets(const std::vector<std::string>& dirs) {
  std::vector<std::string> out;
  for (const std::string& d : dirs) {
    std::vector<std::string> found;
    std::error_code ec;
    if (is_dataset(d) || !fs::is_directory(d, ec)) {
      found.push_back(d);
    } else {
      datasets_below(d, kMaxDatasetSearchDepth, found);
      if (found.empty()) found.push_back(d);  // open() names what is missing
    }
    for (std::string& f : found) {
      const std::string key = fs::path(f).lexically_normal().string();
      const bool seen = std::any_of(out.begin(), out.end(), [&](const std::string& o) {
        return fs::path(o).lexically_normal().string() == key;
      });
      if (!seen) out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace sp::data
