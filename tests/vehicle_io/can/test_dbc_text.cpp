// `can dump` and `can decode` text: what a user reads must carry every field.
#include <gtest/gtest.h>

#include <sstream>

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
  EXPECT_NE(
      dump.find(
          "ACCEL_CMD                   7     16  motorola signed   0.001     0         [-20|20]"),
      std::string::npos)
      << dump;
  EXPECT_NE(dump.find("m/s2"), std::string::npos);
  EXPECT_NE(dump.find("values: 0=off, 1=on"), std::string::npos);
  EXPECT_NE(dump.find("0x00000160 EXT  dlc 1  sender GW  extended"), std::string::npos) << dump;
  EXPECT_NE(
      dump.find(
          "intel    unsigned 2         0         [0|254]               -           m1    ECU"),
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
                      "-0.200 m/s2, MODE: on)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(":: EXT(SEL: 1, A: 2)"), std::string::npos) << text;
  EXPECT_NE(text.find("7FF#00 :: unknown frame id"), std::string::npos) << text;
  EXPECT_NE(text.find("343#FF38 :: [dlc 2 != 8] ACC_CONTROL(ACCEL_CMD: -0.200 m/s2)"),
            std::string::npos)
      << text;
  EXPECT_EQ(stats.frames, 4u);
  EXPECT_EQ(stats.decoded, 3u);
  EXPECT_EQ(stats.unknown_id, 1u);
  EXPECT_EQ(stats.dlc_mismatch, 1u);
}

TEST(CanDbcText, DecodeLogRefusesABadLine) {
  const Database db = parse_dbc_string(kDbc, "t.dbc");
  std::istringstream log("(1.000000) vcan0 343#FF38\ngarbage\n");
  std::ostringstream out;
  EXPECT_THROW(decode_log(db, log, out, "drive.log"), CandumpError);
}

}  // namespace
}  // namespace sp::can
