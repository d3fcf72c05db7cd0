// parse -> validate -> build on inline DBC text: every supported construct, and every refusal
// naming the line and the reason.
#include <gtest/gtest.h>

#include <string>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_load.h"

namespace sp::can {
namespace {

constexpr const char* kGood = R"(VERSION "1.2"

NS_ :
    NS_DESC_
    CM_
    BA_DEF_
    VAL_TABLE_
    SIG_VALTYPE_

BS_:

BU_: ECU1 ECU2 GW

VAL_TABLE_ OnOff 1 "on" 0 "off" ;

BO_ 256 ENGINE: 8 ECU1
 SG_ RPM : 0|16@1+ (0.25,0) [0|16383.75] "rpm" ECU2,GW
 SG_ TEMP : 23|8@0- (1,-40) [-40|215] "degC" ECU2
 SG_ GAIN : 32|32@1- (1,0) [0|0] "" ECU2

BO_ 2147484160 EXT_MSG: 2 GW
 SG_ MODE M : 0|2@1+ (1,0) [0|3] "" ECU1
 SG_ A m0 : 8|8@1+ (1,0) [0|255] "" ECU1
 SG_ B m1 : 8|8@1+ (1,0) [0|255] "" ECU1

BO_TX_BU_ 256 : ECU1,GW;
CM_ "database comment";
CM_ BU_ ECU1 "the engine";
CM_ BO_ 256 "engine status";
CM_ SG_ 256 RPM "multi
line comment with \"quotes\"";
BA_DEF_ BO_ "GenMsgCycleTime" INT 0 65535;
BA_DEF_ SG_ "GenSigStartValue" FLOAT -1e10 1e10;
BA_DEF_DEF_ "GenMsgCycleTime" 100;
BA_DEF_DEF_ "GenSigStartValue" 0;
BA_ "GenMsgCycleTime" BO_ 256 20;
BA_ "GenSigStartValue" SG_ 256 RPM 1.5e2;
VAL_ 256 TEMP -40 "cold" 215 "hot" ;
SIG_VALTYPE_ 256 GAIN : 1;
SIG_GROUP_ 256 grp 1 : RPM TEMP;
)";

TEST(CanDbcParser, ReadsEverySupportedConstruct) {
  const Database db = parse_dbc_string(kGood, "good.dbc");
  EXPECT_EQ(db.version, "1.2");
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"ECU1", "ECU2", "GW"}));
  ASSERT_EQ(db.messages.size(), 2u);
  EXPECT_TRUE(db.value_tables.contains("OnOff"));

  const Message* engine = db.find(256, false);
  ASSERT_NE(engine, nullptr);
  EXPECT_EQ(engine->name, "ENGINE");
  EXPECT_EQ(engine->sender, "ECU1");
  EXPECT_EQ(engine->comment, "engine status");
  ASSERT_TRUE(engine->cycle_time_s.has_value());
  EXPECT_DOUBLE_EQ(*engine->cycle_time_s, 0.020);

  const Signal* rpm = engine->find_signal("RPM");
  ASSERT_NE(rpm, nullptr);
  EXPECT_EQ(rpm->byte_order, ByteOrder::kIntel);
  EXPECT_FALSE(rpm->is_signed);
  EXPECT_DOUBLE_EQ(rpm->factor, 0.25);
  EXPECT_DOUBLE_EQ(rpm->maximum, 16383.75);
  EXPECT_EQ(rpm->unit, "rpm");
  EXPECT_EQ(rpm->receivers, (std::vector<std::string>{"ECU2", "GW"}));
  EXPECT_EQ(rpm->comment, "multi\nline comment with \"quotes\"");

  const Signal* temp = engine->find_signal("TEMP");
  ASSERT_NE(temp, nullptr);
  EXPECT_EQ(temp->byte_order, ByteOrder::kMotorola);
  EXPECT_TRUE(temp->is_signed);
  EXPECT_DOUBLE_EQ(temp->offset, -40.0);
  EXPECT_EQ(temp->choices.at(-40), "cold");
  EXPECT_EQ(temp->choices.at(215), "hot");
  EXPECT_EQ(engine->find_signal("GAIN")->value_type, ValueType::kFloat32);
  EXPECT_FALSE(engine->find_signal("GAIN")->has_range());

  const Message* ext = db.find("EXT_MSG");
  ASSERT_NE(ext, nullptr);
  EXPECT_TRUE(ext->extended);
  EXPECT_EQ(ext->id, 512u);  // bit 31 stripped
  EXPECT_EQ(db.find(512, true), ext);
  EXPECT_EQ(db.find(512, false), nullptr);
  ASSERT_NE(ext->multiplexer(), nullptr);
  EXPECT_EQ(ext->multiplexer()->name, "MODE");
  EXPECT_EQ(ext->find_signal("B")->mux, MuxRole::kMultiplexed);
  EXPECT_EQ(ext->find_signal("B")->mux_value, 1u);
  // Overlapping A/B are exclusive (different mux values): no warning.
  EXPECT_TRUE(db.warnings.empty()) << db.warnings.front();
  // Message without its own BA_ takes the BA_DEF_DEF_ default.
  ASSERT_TRUE(ext->cycle_time_s.has_value());
  EXPECT_DOUBLE_EQ(*ext->cycle_time_s, 0.1);
}

/// Loads `text` and returns the DbcError it throws ("" when it loads).
std::string load_error(const std::string& text, bool strict = false, int* line = nullptr) {
  try {
    (void)parse_dbc_string(text, "bad.dbc", DbcValidateOptions{strict});
  } catch (const DbcError& e) {
    if (line != nullptr) *line = e.line();
    EXPECT_EQ(e.file(), "bad.dbc");
    return e.what();
  }
  return "";
}

constexpr const char* kHead = "VERSION \"\"\nBU_: A\n";  // 2 lines, so messages start on line 3

TEST(CanDbcParser, RefusesMalformedFilesWithLineAndReason) {
  struct Case {
    std::string body;
    int line;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1,0) [0|1] \"unit A\n", 4, "unterminated string"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1x,0) [0|1] \"\" A\n", 4, "bad factor '1x'"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@2+ (1,0) [0|1] \"\" A\n", 4, "byte order must be 0"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1* (1,0) [0|1] \"\" A\n", 4, "unexpected character"},
      {"BO_ 1 M: 2 A\n SG_ S : 8|16@1+ (1,0) [0|1] \"\" A\n", 4, "exceeds the message's dlc of 2"},
      {"BO_ 1 M: 2 A\n SG_ S : 7|16@0+ (1,0) [0|1] \"\" A\n SG_ T : 1|1@1+ (1,0) [0|1] \"\" A\n", 5,
       "overlaps S at bit 1"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|0@1+ (1,0) [0|1] \"\" A\n", 4, "signal length 0 not in 1..64"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (0,0) [0|1] \"\" A\n", 4, "factor must not be 0"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ S : 8|8@1+ (1,0) [0|1] \"\" A\n", 5,
       "duplicate signal M.S"},
      {"BO_ 1 M: 12 A\n", 3, "CAN FD is not supported"},
      {"BO_ 4096 M: 8 A\n", 3, "exceeds 11 bits"},
      {"BO_ 1 M: 8 A\nBO_ 1 N: 8 A\n", 4, "duplicate message id 1"},
      {"BO_ 1 M: 8 A\n SG_ S m1 : 0|8@1+ (1,0) [0|1] \"\" A\n", 3, "no multiplexer"},
      {"BO_ 1 M: 8 A\n SG_ X M : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ S m1M : 8|8@1+ (1,0) [0|1] \"\" "
       "A\n",
       5, "extended multiplexing"},
      {"BO_ 1 M: 8 A\n SG_ X q1 : 0|8@1+ (1,0) [0|1] \"\" A\n", 4,
       "bad multiplexer indicator 'q1'"},
      {"BO_ 1 M: 8 A\nCM_ BO_ 1 \"text\"\n", 4, "missing ';'"},  // reported at end of file
      {"BO_ 1 M: 8 A\nFOO_ 1;\n", 4, "unknown keyword 'FOO_'"},
      {"SG_ S : 0|8@1+ (1,0) [0|1] \"\" A\n", 3, "SG_ outside a BO_"},
      {"BO_ 99999999999 M: 8 A\n", 3, "does not fit 32 bits"},
  };
  for (const Case& c : cases) {
    int line = -1;
    const std::string err = load_error(kHead + c.body, /*strict=*/true, &line);
    EXPECT_NE(err.find(c.reason), std::string::npos) << "body:\n" << c.body << "error: " << err;
    EXPECT_EQ(line, c.line) << err;
    EXPECT_EQ(err.rfind("bad.dbc:" + std::to_string(c.line) + ": ", 0), 0u) << err;
  }
}

TEST(CanDbcParser, OverlapIsAWarningOutsideStrictMode) {
  const std::string text =
      std::string(kHead) +
      "BO_ 1 M: 2 A\n SG_ S : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ ALIAS : 4|4@1+ (1,0) [0|1] \"\" A\n";
  const Database db = parse_dbc_string(text, "alias.dbc");
  ASSERT_EQ(db.warnings.size(), 1u);
  EXPECT_EQ(db.warnings[0], "alias.dbc:5: signal M.ALIAS overlaps S at bit 4");
  EXPECT_NE(load_error(text, /*strict=*/true).find("overlaps"), std::string::npos);
}

TEST(CanDbcParser, DanglingReferencesAreWarnings) {
  const std::string text =
      std::string(kHead) + "BO_ 1 M: 8 A\nCM_ SG_ 1 NOPE \"x\";\nVAL_ 7 X 1 \"a\" ;\n";
  const Database db = parse_dbc_string(text, "d.dbc");
  ASSERT_EQ(db.warnings.size(), 2u);
  EXPECT_NE(db.warnings[0].find("d.dbc:4: CM_ refers to unknown signal 1 NOPE"), std::string::npos);
}

TEST(CanDbcParser, MissingFileIsAnError) {
  try {
    (void)load_dbc_file("no/such/file.dbc");
    FAIL() << "expected DbcError";
  } catch (const DbcError& e) {
    EXPECT_EQ(e.file(), "no/such/file.dbc");
    EXPECT_EQ(e.reason(), "cannot open file");
  }
}

}  // namespace
}  // namespace sp::can
