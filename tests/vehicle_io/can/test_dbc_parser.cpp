// parse -> validate -> build on inline DBC text: every supported construct, and every refusal
// naming the line and the reason.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/dbc_text.h"
#include "vehicle_io/can/signal_codec.h"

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
      {"BO_ 1 M: 8 A\n SG_ S : 0|0@1+ (1,0) [0|1] \"\" A\n", 4, "signal length '0' not in 1..64"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (0,0) [0|1] \"\" A\n", 4, "factor must not be 0"},
      {"BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ S : 8|8@1+ (1,0) [0|1] \"\" A\n", 5,
       "duplicate signal M.S"},
      {"BO_ 1 M: 65 A\n", 3, "dlc '65' exceeds 64 bytes (CAN FD's maximum)"},
      {"BO_ 3221225473 M: 8 A\n", 3, "message M: id 0x40000001 exceeds 29 bits"},
      {"BO_ 1 M: 8 A\nBO_ 1 N: 8 A\n", 4, "duplicate message id 0x1 (N)"},
      {"BO_ 1 M: 8 A\n SG_ S m1 : 0|8@1+ (1,0) [0|1] \"\" A\n", 4, "no multiplexer"},
      {"BO_ 1 M: 8 A\n SG_ X M : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ Y : 8|8@1+ (1,0) [0|1] \"\" A\n"
       " SG_ S m1 : 16|8@1+ (1,0) [0|1] \"\" A\nSG_MUL_VAL_ 1 S Y 1-1;\n",
       7, "SG_MUL_VAL_ S: switch Y is not a multiplexer (M or mNM)"},
      {"BO_ 1 M: 8 A\n SG_ X M : 0|8@1+ (1,0) [0|1] \"\" A\n SG_ S m1 : 8|8@1+ (1,0) [0|1] \"\" A\n"
       "SG_MUL_VAL_ 1 S X 3-1;\n",
       6, "range 3-1 ends before it starts"},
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
  EXPECT_NE(db.warnings[0].find("d.dbc:4: CM_ refers to unknown signal 0x1 NOPE"),
            std::string::npos);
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

// ---- issue 15: refusals turned into acceptance ------------------------------------------

// Regression: names starting with a digit (psa_aee2010_r3.dbc's 0_COUNTER, mazda_2017.dbc's
// message 2017_5, opendbc's test.dbc 64_BIT_LE) were "expected signal name, got '0_COUNTER'".
TEST(CanDbcParser, AcceptsNamesStartingWithADigit) {
  const Database db = parse_dbc_string(std::string(kHead) +
                                           "BU_: 2ND_ECU\n"
                                           "BO_ 100 2017_5: 8 2ND_ECU\n"
                                           " SG_ 0_COUNTER : 0|4@1+ (1,0) [0|15] \"\" 2ND_ECU\n"
                                           "CM_ SG_ 100 0_COUNTER \"rolling counter\";\n"
                                           "VAL_ 100 0_COUNTER 0 \"zero\" ;\n",
                                       "digits.dbc");
  const Message* m = db.find("2017_5");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->sender, "2ND_ECU");
  const Signal* c = m->find_signal("0_COUNTER");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->comment, "rolling counter");
  EXPECT_EQ(c->choices.at(0), "zero");
  EXPECT_EQ(c->receivers, (std::vector<std::string>{"2ND_ECU"}));
}

// Regression: VECTOR__INDEPENDENT_SIG_MSG (id 0xC0000000) was "standard id 1073741824 exceeds
// 11 bits"; other tools skip it, and so do we, with its CM_/BA_/VAL_ references.
TEST(CanDbcParser, SkipsThePseudoMessageVectorIndependentSigMsg) {
  const Database db = parse_dbc_string(
      std::string(kHead) +
          "BO_ 3221225472 VECTOR__INDEPENDENT_SIG_MSG: 0 Vector__XXX\n"
          " SG_ UNPLACED : 0|8@1+ (1,0) [0|0] \"\" Vector__XXX\n"
          "BO_ 1 REAL: 8 A\n"
          "CM_ SG_ 3221225472 UNPLACED \"not on the bus\";\n"
          "VAL_ 3221225472 UNPLACED 1 \"x\" ;\n",
      "pseudo.dbc", {.strict = true});
  ASSERT_EQ(db.messages.size(), 1u);
  EXPECT_EQ(db.messages[0].name, "REAL");
  EXPECT_TRUE(db.warnings.empty()) << db.warnings.front();
}

// Regression: one CAN FD message refused the whole file ("dlc 64 > 8 (CAN FD is not
// supported)"). FD messages load, are marked, and decode from FD frames.
TEST(CanDbcParser, LoadsCanFdMessagesAndDecodesFdFrames) {
  const Database db = parse_dbc_string(
      std::string(kHead) +
          "BO_ 1 BIG: 64 A\n SG_ LAST : 504|8@1+ (1,0) [0|255] \"\" A\n"
          "BO_ 2 SMALL_FD: 8 A\n SG_ X : 0|8@1+ (1,0) [0|255] \"\" A\n"
          "BA_DEF_ BO_ \"VFrameFormat\" ENUM \"StandardCAN\",\"ExtendedCAN\",\"reserved\","
          "\"J1939PG\",\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"reserved\","
          "\"reserved\",\"reserved\",\"reserved\",\"reserved\",\"StandardCAN_FD\",\"ExtendedCAN_FD\";\n"
          "BA_DEF_DEF_ \"VFrameFormat\" \"StandardCAN\";\n"
          "BA_ \"VFrameFormat\" BO_ 2 14;\n",
      "fd.dbc");
  const Message* big = db.find("BIG");
  ASSERT_NE(big, nullptr);
  EXPECT_TRUE(big->fd);
  EXPECT_EQ(big->dlc, 64);
  EXPECT_TRUE(db.find("SMALL_FD")->fd);  // by its VFrameFormat attribute
  CanFrame f;
  f.id = 1;
  f.fd = true;
  f.dlc = 64;
  f.data[63] = 0xAB;
  const DecodeResult d = decode_message(*big, f);
  ASSERT_NE(d.find("LAST"), nullptr);
  EXPECT_EQ(d.find("LAST")->raw, 0xAB);
  EXPECT_FALSE(d.dlc_mismatch);
  EXPECT_NE(dump_dbc(db).find("0x001 BIG  dlc 64  sender A  CAN FD"), std::string::npos);
}

// Regression: only the first error was shown ("and 30 more errors").
TEST(CanDbcParser, ReportsEveryErrorWithItsLineInOneRun) {
  const std::string text = std::string(kHead) +
                           "BO_ 1 M: 8 A\n"
                           " SG_ S : 0|8@2+ (1,0) [0|1] \"\" A\n"    // line 4: syntax
                           " SG_ T : 60|8@1+ (1,0) [0|1] \"\" A\n"   // line 5: past the dlc
                           "CM_ BO_ 1 \"no semicolon\"\n"            // line 6: missing ';'
                           "BO_ 1 DUP: 8 A\n"                        // line 7: duplicate id
                           "VAL_ 1 S 0 \"a\" 1 \"b\"\n"              // line 8: missing ';'
                           "BO_ 2 N: 8 A\n";
  try {
    (void)parse_dbc_string(text, "many.dbc");
    FAIL() << "accepted";
  } catch (const DbcError& e) {
    std::vector<int> lines;
    for (const auto& i : e.issues()) lines.push_back(i.line);
    EXPECT_EQ(lines, (std::vector<int>{4, 5, 6, 7, 8})) << e.what();
    const std::string what = e.what();
    EXPECT_EQ(what.find("more errors"), std::string::npos);
    EXPECT_NE(what.find("many.dbc:4: byte order must be 0 (Motorola) or 1 (Intel), got '2'\n"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("many.dbc:6: missing ';' at the end of this CM_ statement, got 'BO_'"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("many.dbc:8: missing ';' at the end of this VAL_ statement (line 9 "
                        "starts a BO_)"),
              std::string::npos)
        << what;
  }
}

TEST(CanDbcParser, LenientModeWarnsSkipsAndGoesOn) {
  const std::string text = std::string(kHead) +
                           "BO_ 1 M: 8 A\n"
                           " SG_ S : 0|8@2+ (1,0) [0|1] \"\" A\n"
                           " SG_ T : 60|8@1+ (1,0) [0|1] \"\" A\n"
                           " SG_ U : 8|8@1+ (1,0) [0|1] \"\" A\n"
                           "BO_ 1 DUP: 8 A\n"
                           "BO_ 2 N: 8 A\n";
  const Database db = parse_dbc_string(text, "l.dbc", {.lenient = true});
  ASSERT_EQ(db.messages.size(), 2u);
  const Message* m = db.find("M");
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->signals.size(), 1u);
  EXPECT_EQ(m->signals[0].name, "U");
  EXPECT_NE(db.find("N"), nullptr);
  EXPECT_EQ(db.find("DUP"), nullptr);
  ASSERT_EQ(db.warnings.size(), 3u);
  EXPECT_EQ(db.warnings[0], "l.dbc:4: byte order must be 0 (Motorola) or 1 (Intel), got '2' (skipped)");
  EXPECT_EQ(db.warnings[1],
            "l.dbc:5: signal M.T (start 60, length 8) exceeds the message's dlc of 8 bytes "
            "(signal skipped)");
  EXPECT_EQ(db.warnings[2], "l.dbc:7: duplicate message id 0x1 (DUP) (message skipped)");
}

// Extended multiplexing (SG_MUL_VAL_, mNM) was "extended multiplexing (mNM) is not supported".
TEST(CanDbcParser, DecodesExtendedMultiplexing) {
  const Database db = parse_dbc_string(std::string(kHead) +
                                           "BO_ 1 X: 8 A\n"
                                           " SG_ TOP M : 0|4@1+ (1,0) [0|0] \"\" A\n"
                                           " SG_ SUB m1M : 4|4@1+ (1,0) [0|0] \"\" A\n"
                                           " SG_ LEAF m2 : 8|8@1+ (1,0) [0|0] \"\" A\n"
                                           " SG_ WIDE m0 : 16|8@1+ (1,0) [0|0] \"\" A\n"
                                           "SG_MUL_VAL_ 1 SUB TOP 1-1;\n"
                                           "SG_MUL_VAL_ 1 LEAF SUB 2-3;\n"
                                           "SG_MUL_VAL_ 1 WIDE TOP 4-6, 9-9;\n",
                                       "mux.dbc", {.strict = true});
  const Message& m = db.messages.at(0);
  auto names = [&](std::uint8_t b0) {
    CanFrame f;
    f.id = 1;
    f.dlc = 8;
    f.data[0] = b0;
    std::string s;
    for (const auto& d : decode_message(m, f).signals) s += d.signal->name + " ";
    return s;
  };
  EXPECT_EQ(names(0x31), "TOP SUB LEAF ");  // TOP=1 selects SUB; SUB=3 in 2-3 selects LEAF
  EXPECT_EQ(names(0x11), "TOP SUB ");       // SUB=1 not in 2-3
  EXPECT_EQ(names(0x32), "TOP ");           // TOP=2: SUB absent, so LEAF too
  EXPECT_EQ(names(0x05), "TOP WIDE ");      // TOP=5 in 4-6
  EXPECT_EQ(names(0x09), "TOP WIDE ");
  const std::string dump = dump_dbc(db);
  EXPECT_NE(dump.find("m1M of TOP "), std::string::npos) << dump;
  EXPECT_NE(dump.find("m2 of SUB in 2-3 "), std::string::npos) << dump;
  EXPECT_NE(dump.find("m0 of TOP in 4-6,9 "), std::string::npos) << dump;
}

// Attribute definitions and values on every object, BU_ lists, signal groups, environment
// variables, relation attributes: all parsed (EV_/SIG_GROUP_/BA_REL_ parsed and ignored).
TEST(CanDbcParser, AcceptsAttributesOnEveryObjectGroupsAndEnvironmentVariables) {
  const Database db = parse_dbc_string(
      std::string(kHead) +
          "BU_: A B_NODE\n"
          "BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1,0) [0|1] \"\" B_NODE\n"
          "EV_ EnvKlemme15: 0 [0|1] \"\" 0 1 DUMMY_NODE_VECTOR0 Vector__XXX;\n"
          "ENVVAR_DATA_ EnvData: 4;\n"
          "SIG_GROUP_ 1 Group1 1 : S;\n"
          "BA_DEF_ \"BusType\" STRING ;\n"
          "BA_DEF_ BU_ \"NodeLayer\" INT 0 10;\n"
          "BA_DEF_ BO_ \"GenMsgSendType\" ENUM \"Cyclic\",\"NoSendType\";\n"
          "BA_DEF_ SG_ \"GenSigStartValue\" FLOAT 0 100;\n"
          "BA_DEF_ EV_ \"EnvUsage\" HEX 0 255;\n"
          "BA_DEF_REL_ BU_SG_REL_ \"SigTimeout\" INT 0 1000;\n"
          "BA_DEF_DEF_REL_ \"SigTimeout\" 0;\n"
          "BA_ \"BusType\" \"CAN FD\";\n"
          "BA_ \"NodeLayer\" BU_ B_NODE 3;\n"
          "BA_ \"GenMsgSendType\" BO_ 1 0;\n"
          "BA_ \"GenSigStartValue\" SG_ 1 S 2.5;\n"
          "BA_ \"EnvUsage\" EV_ EnvKlemme15 7;\n"
          "BA_REL_ \"SigTimeout\" BU_SG_REL_ B_NODE SG_ 1 S 100;\n"
          "VAL_ EnvKlemme15 0 \"off\" 1 \"on\" ;\n"
          "CM_ EV_ EnvKlemme15 \"ignition\";\n",
      "attrs.dbc", {.strict = true});
  EXPECT_EQ(db.nodes, (std::vector<std::string>{"A", "A", "B_NODE"}));
  EXPECT_EQ(db.attributes.at("BusType"), "CAN FD");
  EXPECT_EQ(db.node_attributes.at("B_NODE").at("NodeLayer"), "3");
  EXPECT_EQ(db.find("M")->attributes.at("GenMsgSendType"), "0");
  EXPECT_EQ(db.find("M")->find_signal("S")->attributes.at("GenSigStartValue"), "2.5");
}

// An id wider than 11 bits without bit 31 (opendbc's GM files) was "standard id 274923520
// exceeds 11 bits"; it can only be a 29-bit id, and is read as one, with a warning.
TEST(CanDbcParser, ReadsAWideIdWithoutTheExtendedFlagAsExtended) {
  const Database db = parse_dbc_string(
      std::string(kHead) + "BO_ 274923520 DOOR: 8 A\nCM_ BO_ 274923520 \"door\";\n", "gm.dbc");
  const Message* m = db.find(274923520u, true);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->comment, "door");
  ASSERT_EQ(db.warnings.size(), 1u);
  EXPECT_EQ(db.warnings[0],
            "gm.dbc:3: message DOOR: id 0x10630000 has more than 11 bits but not the extended "
            "flag (bit 31): read as a 29-bit extended id");
}

TEST(CanDbcParser, ErrorMessagesCutHugeTokens) {
  const std::string err = load_error(std::string(kHead) + "BO_ 1 M: 8 A\n SG_ S : 0|8@1+ (1" +
                                     std::string(100000, 'x') + ",0) [0|1] \"\" A\n");
  EXPECT_LT(err.size(), 200u) << err.substr(0, 300);
  EXPECT_NE(err.find("bad factor '1xxx"), std::string::npos) << err.substr(0, 300);
}

TEST(CanDbcParser, DevZeroIsRefusedAtTheSizeLimit) {
  try {
    (void)load_dbc_file("/dev/zero");
    FAIL() << "accepted";
  } catch (const DbcError& e) {
    EXPECT_NE(e.reason().find("MiB limit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sp::can

namespace sp::can {
namespace {

// Found by fuzz_dbc_parser (UBSan): a multiplexed signal without SG_MUL_VAL_ whose implicit
// switch is not a multiplexer made the validator read the line of a null SG_MUL_VAL_ entry. The
// input is the fuzzer's, kept in the corpus; under the safety gate's UBSan this test is the
// regression check, in the Release suite it checks the outcome is a Database or a DbcError.
TEST(CanDbcParser, FuzzFindingMuxSwitchWithoutEntryIsRefusedOrLoadedCleanly) {
  const std::string path = "tests/fuzz/corpus/fuzz_dbc_parser/regression-mux-switch-null-entry";  // from the root
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const bool lenient : {false, true}) {
    try {
      (void)parse_dbc_string(text, "regression.dbc", {.lenient = lenient});
    } catch (const DbcError& e) {
      EXPECT_NE(std::string(e.what()).find("regression.dbc:"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sp::can
