// The real-world DBC files in ../shared/reference/dbc/ (opendbc) load without error, and
// hand-built frames decode to the values those files define.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::can {
namespace {

const std::string kDir = "../shared/reference/dbc/";

Database load_reference(const std::string& name) {
  return load_dbc_file(kDir + name);
}

#define REQUIRE_REFERENCE(name)                                                                 \
  if (!std::filesystem::exists(kDir + (name))) {                                                \
    GTEST_SKIP() << "reference DBC " << kDir << (name) << " not available (tests run from the " \
                 << "repo root with shared/ beside it)";                                        \
  }

double decoded(const Message& m, const CanFrame& f, const std::string& signal) {
  const DecodeResult r = decode_message(m, f);
  const DecodedSignal* s = r.find(signal);
  EXPECT_NE(s, nullptr) << signal << " not decoded";
  return s != nullptr ? s->value : std::nan("");
}

CanFrame frame_for(const Message& m, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = m.id;
  f.extended = m.extended;
  f.dlc = static_cast<std::uint8_t>(m.dlc);
  std::size_t i = 0;
  for (auto b : bytes) f.data[i++] = b;
  return f;
}

TEST(CanDbcReference, CommaBodyLoads) {
  REQUIRE_REFERENCE("comma_body.dbc");
  const Database db = load_reference("comma_body.dbc");
  EXPECT_EQ(db.version, "0.0.02");
  EXPECT_EQ(db.messages.size(), 14u);
  // MOTORS_DATA: SPEED_L 7|16@0- is bytes 0..1 big-endian; COUNTER 51|4@0+ is byte 6 low nibble.
  const Message& m = *db.find("MOTORS_DATA");
  const CanFrame f = frame_for(m, {0xFF, 0x9C, 0x01, 0x2C, 0, 0, 0x0B, 0x5A});
  EXPECT_DOUBLE_EQ(decoded(m, f, "SPEED_L"), -100.0);
  EXPECT_DOUBLE_EQ(decoded(m, f, "SPEED_R"), 300.0);
  EXPECT_DOUBLE_EQ(decoded(m, f, "COUNTER"), 11.0);
  EXPECT_DOUBLE_EQ(decoded(m, f, "CHECKSUM"), 0x5A);
}

TEST(CanDbcReference, ToyotaPriusLoadsAndDecodesAccelCmd) {
  REQUIRE_REFERENCE("toyota_prius_2010_pt.dbc");
  const Database db = load_reference("toyota_prius_2010_pt.dbc");
  EXPECT_EQ(db.messages.size(), 26u);
  EXPECT_EQ(db.nodes.size(), 5u);
  const Message* acc = db.find(835, false);
  ASSERT_NE(acc, nullptr);
  EXPECT_EQ(acc->name, "ACC_CONTROL");
  EXPECT_EQ(acc->sender, "DSU");
  // ACCEL_CMD 7|16@0- (0.001,0): 0xFF38 = -200 -> -0.2 m/s^2; 0x05DC = 1500 -> 1.5 m/s^2.
  EXPECT_NEAR(decoded(*acc, frame_for(*acc, {0xFF, 0x38}), "ACCEL_CMD"), -0.2, 1e-12);
  EXPECT_NEAR(decoded(*acc, frame_for(*acc, {0x05, 0xDC}), "ACCEL_CMD"), 1.5, 1e-12);
  // Encoding gives back the same bytes.
  const EncodeResult enc = encode_message(*acc, {{"ACCEL_CMD", -0.2}});
  ASSERT_TRUE(enc.ok()) << enc.error;
  EXPECT_EQ(enc.frame.data[0], 0xFF);
  EXPECT_EQ(enc.frame.data[1], 0x38);

  // STEER_ANGLE 3|12@0- (1.5,0): sawtooth from byte 0 bit 3 down, then all of byte 1.
  const Message& steer = *db.find("STEER_ANGLE_SENSOR");
  EXPECT_DOUBLE_EQ(decoded(steer, frame_for(steer, {0x0F, 0xF6}), "STEER_ANGLE"), -15.0);
  EXPECT_DOUBLE_EQ(decoded(steer, frame_for(steer, {0x00, 0x64}), "STEER_ANGLE"), 150.0);
  // WHEEL_SPEED_FR 7|16@0+ (0.0062,-67.67): raw 0x2AAA = 10922 -> 0.0964 mph.
  const Message& ws = *db.find("WHEEL_SPEEDS");
  EXPECT_NEAR(decoded(ws, frame_for(ws, {0x2A, 0xAA}), "WHEEL_SPEED_FR"), 10922 * 0.0062 - 67.67,
              1e-9);
  // Choices and multi-word comments survive.
  EXPECT_EQ(db.find("GEAR_PACKET")->find_signal("GEAR")->choices.at(3), "D");
  EXPECT_NE(db.find(466, false)->find_signal("CRUISE_STATE")->comment.find("Active state is 8"),
            std::string::npos);
}

TEST(CanDbcReference, VwMqbLoadsAndDecodesMultiplexedVin) {
  REQUIRE_REFERENCE("vw_mqb.dbc");
  const Database db = load_reference("vw_mqb.dbc");
  EXPECT_EQ(db.messages.size(), 113u);
  // PLA_01 defines alias signals on the same bits, and some CM_ name signals the file does
  // not define: tolerated, each reported as a warning with its line.
  int overlaps = 0;
  for (const auto& w : db.warnings) {
    overlaps += w.find("overlaps") != std::string::npos;
    EXPECT_TRUE(w.find("overlaps") != std::string::npos ||
                w.find("CM_ refers to unknown") != std::string::npos)
        << w;
  }
  EXPECT_EQ(overlaps, 2);
  EXPECT_NE(std::find(db.warnings.begin(), db.warnings.end(),
                      kDir + "vw_mqb.dbc:91: signal PLA_01.PLA_Bremsverzoegerung overlaps "
                             "PLA_Bremsmoment at bit 36"),
            db.warnings.end());

  // Extended id: BO_ 2549088277 = 0x80000000 | 0x17F00015.
  const Message* kn = db.find("KN_Airbag_01");
  ASSERT_NE(kn, nullptr);
  EXPECT_TRUE(kn->extended);
  EXPECT_EQ(kn->id, 0x17F00015u);

  // VIN_01: VIN_01_MUX M selects which three VIN characters bytes 5..7 carry.
  const Message& vin = *db.find("VIN_01");
  EXPECT_EQ(vin.multiplexer()->name, "VIN_01_MUX");
  const CanFrame mux1 = frame_for(vin, {0x01, 'W', 'V', 'W', 'Z', 'Z', 'Z', '1'});
  const DecodeResult r1 = decode_message(vin, mux1);
  ASSERT_NE(r1.find("VIN_4"), nullptr);
  EXPECT_DOUBLE_EQ(r1.find("VIN_4")->value, 'W');
  EXPECT_DOUBLE_EQ(r1.find("VIN_10")->value, '1');
  EXPECT_EQ(r1.find("VIN_1"), nullptr) << "m0 signal decoded under multiplexer value 1";
  EXPECT_EQ(r1.find("VIN_11"), nullptr) << "m2 signal decoded under multiplexer value 1";
  const DecodeResult r0 = decode_message(vin, frame_for(vin, {0x00, 0, 0, 0, 0, 'W', 'V', 'W'}));
  EXPECT_DOUBLE_EQ(r0.find("VIN_1")->value, 'W');
  EXPECT_EQ(r0.find("VIN_4"), nullptr);

  // A multi-line comment (KBI_Reifenumfang_Sekundaer spans four lines) is kept whole.
  const Signal* tyre = db.find(1720, false)->find_signal("KBI_Reifenumfang_Sekundaer");
  ASSERT_NE(tyre, nullptr);
  EXPECT_NE(tyre->comment.find("KBI_Reifenumfang_Sekundaer"), std::string::npos);
  EXPECT_NE(tyre->comment.find('\n'), std::string::npos);

  // ACC_06 ACC_Sollbeschleunigung_02 24|11@1+ (0.005,-7.22): raw 1444 -> 0.0 m/s^2.
  const Message& acc = *db.find("ACC_06");
  CanFrame f = frame_for(acc, {});
  f.data[3] = 1444 & 0xFF;
  f.data[4] = (1444 >> 8) & 0x07;
  EXPECT_NEAR(decoded(acc, f, "ACC_Sollbeschleunigung_02"), 0.0, 1e-9);
}

}  // namespace
}  // namespace sp::can
