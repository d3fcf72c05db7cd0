#include "nets/dataset/dataset_writer.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>

#include "nets/dataset/labels_csv.h"
#include "nets/dataset/metadata_json.h"

namespace sp::data {
namespace fs = std::filesystem;

DatasetWriter::DatasetWriter(std::string dir, DatasetMeta meta, int jpeg_quality)
    : dir_(std::move(dir)), meta_(std::move(meta)), jpeg_quality_(jpeg_quality) {
  if (meta_.source != "sim" && meta_.source != "import")
    throw std::invalid_argument("DatasetWriter: source must be 'sim' or 'import'");
  // Refuse before touching anything: a dataset is never overwritten and a folder holding other
  // files is never mixed with (or, by the renames below, stripped of) them.
  if (fs::exists(fs::path(dir_) / "dataset.json"))
    throw std::runtime_error(dir_ + ": already holds a dataset (dataset.json); choose another --out");
  if (fs::exists(dir_) && !fs::is_directory(dir_))
    throw std::runtime_error(dir_ + ": exists and is not a directory; choose another --out");
  if (fs::is_directory(dir_) && !fs::is_empty(dir_))
    throw std::runtime_error(dir_ + ": folder is not empty and holds no dataset; refusing to write into it "
                             "(choose a new or empty --out)");
  fs::create_directories(dir_);
  write_index();
}

DatasetWriter::~DatasetWriter() {
  // An open sequence stays .partial: exactly what a crash would leave, and readers skip it.
  if (labels_.is_open()) labels_.close();
}

void DatasetWriter::write_index() const {
  write_file_atomic((fs::path(dir_) / "dataset.json").string(), dataset_to_json(meta_, finished_));
}

void DatasetWriter::begin_sequence(SequenceInfo info) {
  if (open_) throw std::logic_error("DatasetWriter: begin_sequence() while a sequence is open");
  current_ = std::move(info);
  current_.name = sequence_name(next_index_++);
  current_.frames = 0;
  partial_dir_ = (fs::path(dir_) / (current_.name + ".partial")).string();
  // The folder was empty when the writer opened it and names are never reused: anything here is
  // not ours, so it is refused, never removed.
  if (fs::exists(partial_dir_) || fs::exists(fs::path(dir_) / current_.name))
    throw std::runtime_error(partial_dir_ + ": already exists (another writer in " + dir_ + "?)");
  fs::create_directories(fs::path(partial_dir_) / "frames");
  labels_.open(fs::path(partial_dir_) / "labels.csv", std::ios::trunc);
  if (!labels_) throw std::runtime_error("cannot write " + partial_dir_ + "/labels.csv");
  labels_ << labels_csv_header() << '\n';
  open_ = true;
}

void DatasetWriter::add_frame(const cv::Mat& bgr, FrameLabel label) {
  if (!open_) throw std::logic_error("DatasetWriter: add_frame() without an open sequence");
  if (bgr.type() != CV_8UC3 || bgr.cols != meta_.camera.width || bgr.rows != meta_.camera.height)
    throw std::invalid_argument("DatasetWriter: frame must be " + std::to_string(meta_.camera.width) + "x" +
                                std::to_string(meta_.camera.height) + " BGR");
  label.frame = current_.frames;
  char name[32];
  std::snprintf(name, sizeof name, "%06d.jpg", label.frame);
  const std::string path = (fs::path(partial_dir_) / "frames" / name).string();
  if (!cv::imwrite(path, bgr, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality_}))
    throw std::runtime_error("cannot write " + path);
  write_label_row(labels_, label);
  ++current_.frames;
  ++frames_total_;
}

void DatasetWriter::end_sequence(bool ends_with_stop, const std::string& stop_cause) {
  if (!open_) throw std::logic_error("DatasetWriter: end_sequence() without an open sequence");
  labels_.close();
  open_ = false;
  if (current_.frames == 0) {
    fs::remove_all(partial_dir_);
    --next_index_;
    return;
  }
  current_.ends_with_stop = ends_with_stop;
  current_.stop_cause = stop_cause;
  current_.complete = true;
  write_file_atomic((fs::path(partial_dir_) / "sequence.json").string(), sequence_to_json(current_));
  const fs::path final_dir = fs::path(dir_) / current_.name;
  if (fs::exists(final_dir)) throw std::runtime_error(final_dir.string() + ": already exists (another writer?)");
  fs::rename(partial_dir_, final_dir);
  finished_.push_back(current_.name);
  write_index();
}

void DatasetWriter::abandon_sequence() {
  if (!open_) return;
  labels_.close();
  open_ = false;
  frames_total_ -= static_cast<std::size_t>(current_.frames);
  fs::remove_all(partial_dir_);
  --next_index_;
}

}  // namespace sp::data
