// `can dump` and `can decode` text: what a user reads must carry every field.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "vehicle_io/can/candump_log.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/dbc_text.h"

namespace sp::can {
namespace {

constexpr const char* kDbc = R"(VERSION "t"
BU_: ECU GW
BO_ 835 ACC_CONTROL: 8 ECU
 SG_ ACCEL_CMD : 7|16@0- (0.001,0) [-20|20] "m/s2" GW
 SG_ MODE : 16|2@1+ (1,0) [0|3] "" GW
BO_ 2147484000 EXT: 1 GW
 SG_ SEL M : 0|1@1+ (1,0) [0|1] "" ECU
 SG_ A m1 : 1|7@1+ (2,0) [0|254] "" ECU
CM_ BO_ 835 "acceleration command";
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 1000;
BA_ "GenMsgCycleTime" BO_ 835 30;
VAL_ 835 MODE 0 "off" 1 "on" ;
)";

TEST(CanDbcText, DumpListsMessagesAndSignals) {
  const Database db = parse_dbc_string(kDbc, "t.dbc");
  const std::string dump = dump_dbc(db);
  EXPECT_NE(dump.find("2 messages"), std::string::npos);
  EXPECT_NE(dump.find("0x343 ACC_CONTROL  dlc 8  sender ECU  cycle 30 ms"), std::string::npos)
      << dump;
  EXPECT_NE(dump.find("comment: acceleration command"), std::string::npos);
  EXPECT_NE(dump.find("  signal    start len order    sign     factor offset range    unit mux "
                      "receivers\n"),
            std::string::npos)
      << dump;
  EXPECT_NE(dump.find("  ACCEL_CMD 7     16  motorola signed   0.001  0      [-20|20] m/s2 -   GW\n"),
            std::string::npos)
      << dump;
  EXPECT_NE(dump.find("m/s2"), std::string::npos);
  EXPECT_NE(dump.find("values: 0=off, 1=on"), std::string::npos);
  EXPECT_NE(dump.find("0x00000160 EXT  dlc 1  sender GW  extended"), std::string::npos) << dump;
  EXPECT_NE(dump.find("  A      1     7   intel unsigned 2      0      [0|254] -    m1 of SEL ECU"),
            std::string::npos)
      << dump;
  // Sorted by id: standard 0x343 before extended.
  EXPECT_LT(dump.find("ACC_CONTROL"), dump.find("EXT"));
}

TEST(CanDbcText, DecodeLogPrintsEveryFrame) {
  const Database db = parse_dbc_string(kDbc, "t.dbc");
  std::istringstream log(
      "(1.000000) vcan0 343#FF38010000000000\n"
      "(1.010000) vcan0 00000160#03\n"
      "(1.020000) vcan0 7FF#00\n"
      "(1.030000) vcan0 343#FF38\n");
  std::ostringstream out;
  const DecodeLogStats stats = decode_log(db, log, out);
  const std::string text = out.str();
  EXPECT_NE(text.find("(0000000001.000000) vcan0 343#FF38010000000000 :: ACC_CONTROL(ACCEL_CMD: "
                      "-0.2 m/s2, MODE: on)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(":: EXT(SEL: 1, A: 2)"), std::string::npos) << text;
  EXPECT_NE(text.find("7FF#00 :: unknown frame id"), std::string::npos) << text;
  EXPECT_NE(text.find("343#FF38 :: [dlc 2 != 8] ACC_CONTROL(ACCEL_CMD: -0.2 m/s2)"),
            std::string::npos)
      << text;
  EXPECT_EQ(stats.frames, 4u);
  EXPECT_EQ(stats.decoded, 3u);
  EXPECT_EQ(stats.unknown_id, 1u);
  EXPECT_EQ(stats.dlc_mismatch, 1u);
}

TEST(CanDbcText, DecodeLogReportsABadLineAndGoesOnUnlessStrict) {
  const Database db = parse_dbc_string(kDbc, "t.dbc");
  std::istringstream log("(1.000000) vcan0 343#FF38\ngarbage\n(2.000000) vcan0 343#FF38\n");
  std::ostringstream out;
  std::vector<std::string> bad;
  const DecodeLogStats s =
      decode_log(db, log, out, "drive.log", {}, [&](const std::string& m) { bad.push_back(m); });
  EXPECT_EQ(s.frames, 2u);
  EXPECT_EQ(s.bad_lines, 1u);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].rfind("drive.log:2: ", 0), 0u) << bad[0];
  std::istringstream again("(1.000000) vcan0 343#FF38\ngarbage\n");
  EXPECT_THROW(decode_log(db, again, out, "drive.log", {.strict = true}), CandumpError);
}

// Regression (issue 15): factor 0.25 printed 0.25 as "0.2"; 0.0625 and 0.01587 were cut off.
TEST(CanDbcText, PrintsPhysicalValuesExactly) {
  Signal s;
  s.factor = 0.25;
  EXPECT_EQ(format_value(s, 1 * 0.25), "0.25");
  s.factor = 0.0625;
  EXPECT_EQ(format_value(s, 3 * 0.0625), "0.1875");
  s.factor = 0.01587;
  EXPECT_EQ(format_value(s, 7 * 0.01587), "0.11109");
  s.factor = 0.1;
  EXPECT_EQ(format_value(s, 3 * 0.1), "0.3");  // not 0.30000000000000004
  s.factor = 1.0 / 3.0;
  EXPECT_EQ(std::stod(format_value(s, 2 * s.factor)), 2 * s.factor);  // round-trips
  s.factor = 1.0;
  s.offset = -40;
  EXPECT_EQ(format_value(s, 215 - 40), "175");
  s.value_type = ValueType::kFloat32;
  s.offset = 0;
  EXPECT_EQ(format_value(s, static_cast<double>(0.1f)), "0.1");
}

// Regression (issue 15): `can dump` columns ran together on long names.
TEST(CanDbcText, DumpColumnsStayAlignedWithLongNames) {
  const std::string text = std::string(kDbc) +
                           "BO_ 100 LONG: 8 GW\n SG_ A_VERY_LONG_SIGNAL_NAME_OF_FORTY_FOUR_CHARS_X : 0|8@1+ "
                           "(1,0) [0|1] \"a_long_unit_name\" ECU\n SG_ B : 8|8@1+ (1,0) [0|1] \"\" ECU\n";
  const std::string dump = dump_dbc(parse_dbc_string(text, "t.dbc"));
  const std::size_t at = dump.find("0x064 LONG");
  ASSERT_NE(at, std::string::npos) << dump;
  std::istringstream lines(dump.substr(at));
  std::string title, header, row1, row2;
  std::getline(lines, title);
  std::getline(lines, header);
  std::getline(lines, row1);
  std::getline(lines, row2);
  for (const char* col : {"start", "unit", "receivers"}) {
    const std::size_t c = header.find(col);
    ASSERT_NE(c, std::string::npos);
    EXPECT_EQ(row1[c - 1], ' ') << col << "\n" << header << "\n" << row1;
    EXPECT_NE(row1[c], ' ') << col << "\n" << header << "\n" << row1;
    EXPECT_NE(row2[c], ' ') << col << "\n" << header << "\n" << row2;
  }
}

// Every candump corpus file decodes with the corpus DBC; remote frames are not decoded (issue
// 15: "123#R8" was decoded as all-zero signals), FD frames decode FD messages.
TEST(CanDbcText, DecodesEveryCandumpCorpusFile) {
  const Database db = load_dbc_file("tests/data/candump/sample.dbc", {.strict = true});
  std::string all;
  for (const char* f : {"l_padded_interfaces.log", "lx_direction.log", "dropcount.log",
                        "len8_dlc_and_remote.log", "fd_frames.log", "nanoseconds.log",
                        "zero_relative.log", "plain.txt", "plain_ta_x_fd.txt",
                        "plain_date_ascii_error.txt"}) {
    std::ifstream in(std::string("tests/data/candump/") + f);
    ASSERT_TRUE(in) << f;
    std::ostringstream out;
    std::vector<std::string> bad;
    const DecodeLogStats s =
        decode_log(db, in, out, f, {}, [&](const std::string& m) { bad.push_back(m); });
    EXPECT_TRUE(bad.empty()) << f << ": " << bad.front();
    EXPECT_GT(s.frames, 0u) << f;
    all += out.str();
  }
  EXPECT_NE(all.find("123#DEADBEEF :: STATUS(SPEED: 11127.5 km/h, TEMP: -28.125 degC, MODE: 239)"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("321#R8 :: WHEELS remote request (dlc 8)"), std::string::npos) << all;
  EXPECT_EQ(all.find("321#R8 :: WHEELS("), std::string::npos) << all;
  EXPECT_NE(all.find("456##1000102030405060708090A0B :: FD_DATA(COUNTER: 0, TAIL: 11)"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find(":: FD_BIG(LAST: 255)"), std::string::npos) << all;
  EXPECT_NE(all.find("12345678#0011 :: EXT_STATUS(VALUE: 69.06624 V)"), std::string::npos)
      << all;
}

}  // namespace
}  // namespace sp::can
