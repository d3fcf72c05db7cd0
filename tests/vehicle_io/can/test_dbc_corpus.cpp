// The interoperability corpus (tests/data/dbc, sources and licences in tests/data/README.md):
// every accepted file loads in the default mode; every refused file is refused with the exact
// first error it has (a defect of the file, not of the parser) and loads with --lenient.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/dbc_text.h"

namespace sp::can {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator("tests/data/dbc/" + dir)) {
    if (e.path().extension() == ".dbc") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class CanDbcCorpusAccepted : public ::testing::TestWithParam<std::string> {};

TEST_P(CanDbcCorpusAccepted, Loads) {
  const Database db = load_dbc_file(GetParam());
  // issue_62.dbc holds only the skipped VECTOR__INDEPENDENT_SIG_MSG
  EXPECT_EQ(db.messages.empty(), GetParam().ends_with("issue_62.dbc")) << GetParam();
  EXPECT_NE(dump_dbc(db).find(GetParam()), std::string::npos);
}

std::vector<std::string> accepted() {
  std::vector<std::string> all;
  for (const char* d : {"opendbc", "opendbc_generator", "cantools"}) {
    for (auto& f : files_in(d)) all.push_back(std::move(f));
  }
  return all;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = fs::path(info.param).parent_path().filename().string() + "_" +
                  fs::path(info.param).stem().string();
  for (char& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Files, CanDbcCorpusAccepted, ::testing::ValuesIn(accepted()), test_name);

struct Refused {
  std::string file;
  std::size_t errors;
  std::string first;  ///< what() of the first issue, exactly
};

class CanDbcCorpusRefused : public ::testing::TestWithParam<Refused> {};

TEST_P(CanDbcCorpusRefused, IsRefusedWithTheFilesOwnErrorAndLoadsLeniently) {
  const std::string path = "tests/data/dbc/refused/" + GetParam().file;
  try {
    (void)load_dbc_file(path);
    FAIL() << path << " loaded";
  } catch (const DbcError& e) {
    EXPECT_EQ(e.issues().size(), GetParam().errors) << e.what();
    EXPECT_EQ(path + ":" + std::to_string(e.line()) + ": " + e.reason(),
              path + ":" + GetParam().first)
        << e.what();
  }
  const Database db = load_dbc_file(path, {.lenient = true});
  EXPECT_FALSE(db.messages.empty());
  EXPECT_GE(db.warnings.size(), GetParam().errors);
}

INSTANTIATE_TEST_SUITE_P(
    Files, CanDbcCorpusRefused,
    ::testing::Values(
        Refused{"toyota_radar_dsu_tssp.dbc", 6,
                "138: missing ';' at the end of this CM_ statement, got 'BO_'"},
        Refused{"mazda_2017.dbc", 3,
                "290: signal HVAC.NEW_SIGNAL_4 (start 56, length 5) exceeds the message's dlc of "
                "8 bytes"},
        Refused{"toyota_2017_ref_pt.dbc", 32, "387: message BDB1F01_14: id 0x40140639 exceeds 29 bits"},
        Refused{"gm_global_a_powertrain_generator.dbc", 1, "352: missing ';' for VAL_ statement"},
        Refused{"bad_message_length.dbc", 1,
                "40: signal Message1.Signal1 (start 8, length 1) exceeds the message's dlc of 1 "
                "bytes"},
        Refused{"issue_199_extended.dbc", 1,
                "45: message DriverDoorStatus: id 0x7FFFFFFF exceeds 29 bits"}),
    [](const ::testing::TestParamInfo<Refused>& p) {
      std::string n = fs::path(p.param.file).stem().string();
      for (char& c : n) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return n;
    });

}  // namespace
}  // namespace sp::can
