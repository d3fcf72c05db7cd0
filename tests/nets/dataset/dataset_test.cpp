#include "nets/dataset/dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nets/dataset/dataset_writer.h"
#include "support/temp_dir.h"
#include "synthetic.h"

namespace sp::data {
namespace {
namespace fs = std::filesystem;

class DatasetTest : public ::testing::Test {
 protected:
  /// Two complete sequences (5 and 3 frames), optionally a third left open (a crash).
  void write(bool leave_partial) {
    DatasetMeta m;
    m.id = "test-id";
    m.track = "t";
    m.seed = 7;
    DatasetWriter w(dir_.path().string(), m);
    const Sequence a = test::synthetic_sequence({1, 2, 3, 0.05, 0.0}, "drive", true, "barrier");
    SequenceInfo ia = a.info;
    ia.style = "calm";
    w.begin_sequence(ia);
    for (std::size_t k = 0; k < a.frames.size(); ++k) w.add_frame(a.frames[k], a.labels[k]);
    w.end_sequence(true, "barrier");
    const Sequence b = test::synthetic_sequence({0.3, 1.0, 2.0});
    SequenceInfo ib = b.info;
    ib.is_restart = true;
    w.begin_sequence(ib);
    for (std::size_t k = 0; k < b.frames.size(); ++k) w.add_frame(b.frames[k], b.labels[k]);
    w.end_sequence(false, "");
    if (leave_partial) {
      w.begin_sequence(ib);
      w.add_frame(b.frames[0], b.labels[0]);
    }
  }
  sp::test::TempDir dir_{"sp_dataset"};
};

TEST_F(DatasetTest, RoundTripKeepsInfoLabelsAndPixels) {
  write(false);
  const Dataset ds = Dataset::open(dir_.path().string());
  EXPECT_EQ(ds.id(), "test-id");
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_EQ(ds.frame_count(), 8u);
  EXPECT_EQ(ds.info(0).name, "seq_000000");
  EXPECT_TRUE(ds.info(0).ends_with_stop);
  EXPECT_EQ(ds.info(0).stop_cause, "barrier");
  EXPECT_EQ(ds.info(0).style, "calm");
  EXPECT_TRUE(ds.info(1).is_restart);
  EXPECT_DOUBLE_EQ(ds.labels(0)[2].speed_mps, 3.0);
  EXPECT_DOUBLE_EQ(ds.labels(0)[1].stop_dist_m, 0.2);
  EXPECT_TRUE(std::isinf(ds.labels(1)[0].stop_dist_m));  // -1 on disk
  EXPECT_EQ(ds.labels(1)[2].scenario_id, "B1T0L0");
  const cv::Mat f = ds.frame(0, 3);
  ASSERT_EQ(f.size(), cv::Size(320, 240));
  EXPECT_NEAR(f.at<cv::Vec3b>(10, 10)[0], 3, 3);  // JPEG q92 of a flat colour
  EXPECT_GT(f.at<cv::Vec3b>(120, 160)[1], 240);
}

TEST_F(DatasetTest, CrashMidRecordLeavesFinishedSequencesReadable) {
  write(true);  // the writer is destroyed with the third sequence open, as in a crash
  ASSERT_TRUE(fs::exists(dir_.path() / "seq_000002.partial"));
  const Dataset ds = Dataset::open(dir_.path().string());
  EXPECT_EQ(ds.size(), 2u);
  ASSERT_EQ(ds.partial_sequences().size(), 1u);
  EXPECT_EQ(ds.partial_sequences()[0], "seq_000002.partial");
}

TEST_F(DatasetTest, CorruptLabelsRefusedWithLineNumber) {
  write(false);
  const fs::path csv = dir_.path() / "seq_000000" / "labels.csv";
  std::vector<std::string> lines;
  {
    std::ifstream in(csv);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  lines[3].replace(lines[3].find(',') + 1, 0, "x");  // row of frame 2: t_s = "x0.1"
  {
    std::ofstream out(csv);
    for (const auto& l : lines) out << l << "\n";
  }
  try {
    (void)Dataset::open(dir_.path().string());
    FAIL() << "corrupt labels.csv accepted";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.line(), 4);
    EXPECT_NE(e.file().find("labels.csv"), std::string::npos);
    EXPECT_NE(e.reason().find("t_s"), std::string::npos);
  }
}

TEST_F(DatasetTest, MissingFrameRefused) {
  write(false);
  fs::remove(dir_.path() / "seq_000001" / "frames" / "000002.jpg");
  try {
    (void)Dataset::open(dir_.path().string());
    FAIL() << "missing frame accepted";
  } catch (const DatasetError& e) {
    EXPECT_NE(e.file().find("000002.jpg"), std::string::npos);
    EXPECT_NE(e.reason().find("missing frame"), std::string::npos);
  }
}

TEST_F(DatasetTest, TruncatedLabelsRefused) {
  write(false);
  const fs::path csv = dir_.path() / "seq_000001" / "labels.csv";
  std::ofstream(csv, std::ios::trunc) << "frame,t_s\n";
  EXPECT_THROW((void)Dataset::open(dir_.path().string()), DatasetError);
}

TEST_F(DatasetTest, WriterRefusesExistingDataset) {
  write(false);
  EXPECT_THROW(DatasetWriter(dir_.path().string(), DatasetMeta{}), std::runtime_error);
}

}  // namespace
}  // namespace sp::data

namespace sp::data {
namespace {

// What `train --data` takes: `record` over several tracks writes OUT/NNN_<track>/, and DAgger's
// rounds hold such a record and a single dataset side by side (dagger2/generated/*/, dagger2/replica).
// Before, only one level was searched, and `train --data dagger2` silently took the replica alone.
TEST(FindDatasets, AFolderStandsForEveryDatasetBelowItInPathOrder) {
  sp::test::TempDir dir("sp_find_datasets");
  const fs::path root = dir.path();
  auto make = [&](const std::string& rel) {
    fs::create_directories(root / rel);
    std::ofstream(root / rel / "dataset.json") << "{}";
  };
  make("dagger2/replica");
  make("dagger2/generated/001_gen_2");
  make("dagger2/generated/000_gen_1");
  make("single");
  fs::create_directories(root / "dagger2/generated/002_gen_3.partial");  // a crashed record: not a dataset
  fs::create_directories(root / "empty/nothing");
  make("single/seq_000000/not_a_dataset");  // below a dataset: never searched
  const std::string r = root.string();

  EXPECT_EQ(find_datasets({r + "/dagger2"}),
            (std::vector<std::string>{r + "/dagger2/generated/000_gen_1", r + "/dagger2/generated/001_gen_2",
                                      r + "/dagger2/replica"}));
  // A dataset is itself; each is taken once, in the order the folders were given.
  EXPECT_EQ(find_datasets({r + "/single", r + "/dagger2/replica", r + "/dagger2"}),
            (std::vector<std::string>{r + "/single", r + "/dagger2/replica", r + "/dagger2/generated/000_gen_1",
                                      r + "/dagger2/generated/001_gen_2"}));
  // Nothing below, or not a directory: kept as given, for Dataset::open to name what is missing.
  EXPECT_EQ(find_datasets({r + "/empty", r + "/missing"}), (std::vector<std::string>{r + "/empty", r + "/missing"}));
  EXPECT_THROW(Dataset::open(r + "/empty"), DatasetError);
}

TEST(FindDatasets, TheSearchStopsAtItsDepthBound) {
  sp::test::TempDir dir("sp_find_datasets_depth");
  // A dataset `levels` folders below `root`.
  auto nest = [&](const std::string& root, int levels) {
    fs::path p = dir.path() / root;
    for (int i = 0; i < levels; ++i) p /= "d" + std::to_string(i);
    fs::create_directories(p);
    std::ofstream(p / "dataset.json") << "{}";
    return p.string();
  };
  const std::string at_bound = nest("near", kMaxDatasetSearchDepth);
  nest("far", kMaxDatasetSearchDepth + 1);
  EXPECT_EQ(find_datasets({(dir.path() / "near").string()}), std::vector<std::string>{at_bound});
  const std::string far = (dir.path() / "far").string();
  EXPECT_EQ(find_datasets({far}), std::vector<std::string>{far});
}

}  // namespace
}  // namespace sp::data
