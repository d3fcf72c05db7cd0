// The dataset loaders under hostile files (issue 15): every reproducer refused with
// FILE:LINE: field: reason, never a crash, a hang or an allocation of the whole input (how fast:
// bench/app/input_refusal_bench).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "nets/dataset/bounded_read.h"
#include "nets/dataset/dataset.h"
#include "nets/dataset/dataset_writer.h"
#include "nets/dataset/labels_csv.h"
#include "nets/dataset/metadata_json.h"
#include "support/hostile_inputs.h"
#include "support/temp_dir.h"
#include "synthetic.h"

namespace sp::data {
namespace {
namespace fs = std::filesystem;

class DatasetBounds : public ::testing::Test {
 protected:
  std::string put(const std::string& name, const std::string& text) {
    const fs::path p = dir_.path() / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  /// The message of the DatasetError thrown by f.
  template <typename F>
  std::string refusal(F&& f) {
    try {
      f();
    } catch (const DatasetError& e) {
      return e.what();
    }
    ADD_FAILURE() << "not refused";
    return {};
  }
  static std::string index_json(const std::string& sequences) {
    return "{\"format\":\"speedpilot-dataset\",\"version\":1,\"id\":\"x\",\"source\":\"sim\",\n"
           "\"camera\":{\"width\":320,\"height\":240,\"hfov_deg\":60,\"height_m\":1.3,\"rate_hz\":20},\n"
           "\"sequences\":" + sequences + "}\n";
  }
  sp::test::TempDir dir_{"sp_bounds"};
};

// Reproducer: JSON nested 100 000 deep crashed `dataset stats` (SIGSEGV in the recursive parse).
TEST_F(DatasetBounds, DatasetJsonNested100000DeepIsRefusedWithItsLine) {
  const std::string path = put("dataset.json", sp::test::deeply_nested_json("{\n\"format\":", 100000, "}"));
  const std::string msg = refusal([&] { (void)parse_dataset_json(path); });
  EXPECT_EQ(msg, path + ":2: JSON nested deeper than 64 levels (refused)");
  // Through Dataset::open, as `dataset stats` calls it.
  EXPECT_NE(refusal([&] { (void)Dataset::open(dir_.path().string()); }).find("nested deeper"), std::string::npos);
}

// Reproducer: sequence.json nested 100 000 deep (the "appearance" object is copied and dumped).
TEST_F(DatasetBounds, SequenceJsonNested100000DeepIsRefused) {
  const std::string path = put("seq_000000/sequence.json", "{\"appearance\":" + std::string(100000, '{'));
  EXPECT_EQ(refusal([&] { (void)parse_sequence_json(path); }), path + ":1: JSON nested deeper than 64 levels (refused)");
}

// Reproducer: dataset.json accepted duplicate sequence names (stats counted them twice).
TEST_F(DatasetBounds, DuplicateSequenceNamesAreRefused) {
  const std::string path = put("dataset.json", index_json("[\"seq_000000\",\n\"seq_000001\",\n\"seq_000000\"]"));
  EXPECT_EQ(refusal([&] { (void)parse_dataset_json(path); }),
            path + ":5: sequences[2]: sequence 'seq_000000' listed twice");
}

TEST_F(DatasetBounds, SequenceNamesMustStayInsideTheDataset) {
  for (const char* bad : {"\"../../etc\"", "\"a/b\"", "\".hidden\"", "\"\""}) {
    const std::string path = put("dataset.json", index_json(std::string("[") + bad + "]"));
    EXPECT_NE(refusal([&] { (void)parse_dataset_json(path); }).find("sequences[0]: "), std::string::npos) << bad;
  }
}

// Reproducer: error messages printed the whole offending token (up to 20 MB).
TEST_F(DatasetBounds, HugeTokensAreClippedInMessages) {
  const std::string huge(5u << 20, 'x');
  const std::string p1 = put("dataset.json", "{\"format\":\"speedpilot-dataset\",\"version\":1,\"id\":\"x\",\"source\":\"" +
                                                 huge + "\"}");
  const std::string m1 = refusal([&] { (void)parse_dataset_json(p1); });
  EXPECT_LT(m1.size(), 400u) << m1.substr(0, 400);
  EXPECT_NE(m1.find("source: "), std::string::npos);
  const std::string p2 = put("bad.json", "{\"a\": " + huge + "}");  // a syntax error on a 5 MB literal
  const std::string m2 = refusal([&] { (void)parse_dataset_json(p2); });
  EXPECT_LT(m2.size(), 400u);
  EXPECT_NE(m2.find(p2 + ":1: corrupt JSON"), std::string::npos) << m2;
}

TEST_F(DatasetBounds, OutOfRangeAndFractionalIntegersAreRefusedNotTruncated) {
  // 1e30 as an int was undefined behaviour in the old get<int>(); a float is never truncated.
  const std::string p1 = put("seq_000000/sequence.json",
                             "{\"name\":\"seq_000000\",\"lap\":1,\"kind\":\"drive\",\"ends_with_stop\":false,\n"
                             "\"stop_cause\":\"\",\"is_restart\":false,\n\"frames\":1e30,\"complete\":true}");
  EXPECT_EQ(refusal([&] { (void)parse_sequence_json(p1); }), p1 + ":3: frames: 1e+30 is not an integer");
  const std::string p2 = put("dataset.json", "{\"format\":\"speedpilot-dataset\",\"version\":1,\"id\":\"x\",\"source\":\"sim\",\n"
                                             "\"camera\":{\"width\":100000,\"height\":240,\"hfov_deg\":60,\"height_m\":1.3,\"rate_hz\":20},\n"
                                             "\"sequences\":[]}");
  EXPECT_EQ(refusal([&] { (void)parse_dataset_json(p2); }), p2 + ":2: camera.width: 100000 is out of range [1, 8192]");
}

TEST_F(DatasetBounds, OversizedJsonIsRefusedBeforeItIsRead) {
  const std::string path = put("dataset.json", std::string(Limits::kMaxIndexBytes + 1, ' '));
  EXPECT_NE(refusal([&] { (void)parse_dataset_json(path); }).find("larger than 16777216 bytes"), std::string::npos);
}

TEST_F(DatasetBounds, LabelsCsvLineLengthIsBoundedWithoutReadingTheLine) {
  // 50 MB on one line: refused after kMaxCsvLineChars bytes, with its line number.
  const std::string path = put("labels.csv", sp::test::csv_with_huge_line(labels_csv_header(), 50u << 20));
  EXPECT_EQ(refusal([&] { (void)read_labels_csv(path); }), path + ":2: line longer than 4096 characters (refused)");
}

TEST_F(DatasetBounds, LabelsCsvTextCellsAndSpeedsAreBounded) {
  FrameLabel l;
  std::ostringstream row;
  write_label_row(row, l);
  std::string good = row.str();
  // stop_cause is column 13 (index 12): 12 commas precede it.
  std::size_t pos = 0;
  for (int k = 0; k < 12; ++k) pos = good.find(',', pos) + 1;
  const std::string cell(100, 'c');
  const std::string bad_text = good.substr(0, pos) + cell + good.substr(pos);
  const std::string p1 = put("a.csv", labels_csv_header() + "\n" + bad_text);
  EXPECT_NE(refusal([&] { (void)read_labels_csv(p1); }).find(":2: column stop_cause: 'cccc"), std::string::npos);
  l.speed_mps = 1e6;
  std::ostringstream fast;
  write_label_row(fast, l);
  const std::string p2 = put("b.csv", labels_csv_header() + "\n" + fast.str());
  EXPECT_EQ(refusal([&] { (void)read_labels_csv(p2); }), p2 + ":2: speed above 150 m/s (refused)");
  // A non-finite cell is named and clipped.
  const std::string p3 = put("c.csv", labels_csv_header() + "\n0,nan" + std::string(1000, '0') + good.substr(good.find(',', 2)));
  const std::string m3 = refusal([&] { (void)read_labels_csv(p3); });
  EXPECT_NE(m3.find(":2: column t_s: 'nan"), std::string::npos) << m3;
  EXPECT_LT(m3.size(), 300u);
}

TEST_F(DatasetBounds, JsonScanFindsTheLineOfAPointer) {
  const std::string text = "{\n \"a\": [1,\n {\"b\": 2},\n 3],\n \"c\": {\"d\": [true, \"x,]\", null]}}";
  EXPECT_EQ(json_scan(text, 10, "/a").pointer_line, 2);
  EXPECT_EQ(json_scan(text, 10, "/a/1/b").pointer_line, 3);
  EXPECT_EQ(json_scan(text, 10, "/a/2").pointer_line, 4);
  EXPECT_EQ(json_scan(text, 10, "/c/d/2").pointer_line, 5);
  EXPECT_EQ(json_scan(text, 10, "/zz").pointer_line, 0);
  EXPECT_EQ(json_scan(text, 3, "").too_deep_at, std::string::npos);
  EXPECT_EQ(json_scan(text, 2, "").too_deep_at, text.find("{\"b\""));
}

TEST_F(DatasetBounds, ClipKeepsShortTextAndCutsLongText) {
  EXPECT_EQ(clip("abc", 5), "abc");
  EXPECT_EQ(clip(std::string(10, 'z'), 4), "zzzz... (10 bytes)");
}

// Reproducer: `record --out DIR` into a non-empty folder without dataset.json deleted what was
// there (remove_all in the writer).
TEST_F(DatasetBounds, WriterRefusesANonEmptyFolderThatIsNotADatasetAndDeletesNothing) {
  const std::string keep = put("seq_000000/precious.txt", "my thesis");
  const std::string other = put("notes.txt", "notes");
  DatasetMeta m;
  m.id = "t";
  try {
    DatasetWriter w(dir_.path().string(), m);
    FAIL() << "a non-empty folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not empty and holds no dataset"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(keep));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_FALSE(fs::exists(dir_.path() / "dataset.json"));
  // A file where the folder should be is refused too; an empty folder is fine.
  EXPECT_THROW(DatasetWriter(other, m), std::runtime_error);
  const fs::path empty = dir_.path() / "empty";
  fs::create_directories(empty);
  DatasetWriter ok(empty.string(), m);
  EXPECT_TRUE(fs::exists(empty / "dataset.json"));
}

}  // namespace
}  // namespace sp::data
